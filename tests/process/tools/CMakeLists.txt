# Every tools/ script: --help prints its usage and does nothing else.
add_test(NAME "tools: every tool's --help prints its usage, exits 0 within seconds and builds nothing"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_tool_help.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("tools: every tool's --help prints its usage, exits 0 within seconds and builds nothing"
                     PROPERTIES TIMEOUT 200 LABELS "process;tools")
