# Every shipped case file validates against both programs' keys (the case
# files cannot drift from the parsers), and a broken one is refused.
if(TARGET rotorship-case-doc)
  file(GLOB_RECURSE case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
  foreach(f ${case_files})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
    add_test(NAME "case file valid: ${rel}" COMMAND rotorship-case-doc --check ${f})
    set_tests_properties("case file valid: ${rel}" PROPERTIES LABELS "regression;coupling" TIMEOUT 30)
  endforeach()
  add_test(NAME "case file with errors is refused with every problem listed"
           COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh
                   "3 problems in case file.*coupling.mode.*did you mean 'two-way'.*cfd.boundaries\\[0\\].type.*flightsim.initial.altitude"
                   $<TARGET_FILE:rotorship-case-doc> --check ${CMAKE_CURRENT_SOURCE_DIR}/broken_case.yaml)
  set_tests_properties("case file with errors is refused with every problem listed" PROPERTIES
    LABELS "regression;coupling" TIMEOUT 30)
  add_test(NAME "case file whose boundary names a group its geometry file lacks is refused, naming file and groups"
           COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh
                   "ship_bad_group.yaml:15.*'superstructure'.*lha.geo has the groups deck, hull, island"
                   $<TARGET_FILE:rotorship-case-doc> --check ${CMAKE_CURRENT_SOURCE_DIR}/ship_bad_group.yaml)
  set_tests_properties("case file whose boundary names a group its geometry file lacks is refused, naming file and groups"
    PROPERTIES LABELS "regression;coupling" TIMEOUT 30)
endif()
