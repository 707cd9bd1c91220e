# cmake --install into a temporary prefix; the installed program runs a case from another directory.
add_test(NAME "install: the installed rotorship-flightsim runs cases/flightsim-hover/hover.yaml from another directory"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_installed.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("install: the installed rotorship-flightsim runs cases/flightsim-hover/hover.yaml from another directory"
                     PROPERTIES TIMEOUT 120 LABELS "process;install")
