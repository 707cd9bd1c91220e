# Every shipped case file validates against both programs' keys (the case
# files cannot drift from the parsers), and a broken one is refused.
file(GLOB_RECURSE case_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cases/*.yaml)
foreach(f ${case_files})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
  add_test(NAME "coupling: case file valid: ${rel}" COMMAND rotorship-case-doc --check ${f})
  set_tests_properties("coupling: case file valid: ${rel}" PROPERTIES LABELS "regression;coupling" TIMEOUT 30)
endforeach()
add_test(NAME "coupling: a case file with errors is refused with every problem listed"
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh
                 "3 problems in case file.*coupling.mode.*did you mean 'two-way'.*cfd.boundaries\\[0\\].type.*flightsim.initial.altitude"
                 $<TARGET_FILE:rotorship-case-doc> --check ${CMAKE_CURRENT_SOURCE_DIR}/broken_case.yaml)
set_tests_properties("coupling: a case file with errors is refused with every problem listed" PROPERTIES
  LABELS "regression;coupling" TIMEOUT 30)

# One wind profile for both programs: an unknown wind.profile is the same error in each.
set(args_rotorship-flightsim "")
set(args_rotorship-cfd --standalone)
foreach(program rotorship-flightsim rotorship-cfd)
  add_test(NAME "coupling: a case file with an unknown wind.profile is refused by ${program}, naming the key and the choices"
           COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh
                   "unknown_wind_profile.yaml:9.*wind.profile.*sheared.*uniform.*power-law.*log-law"
                   $<TARGET_FILE:${program}> ${CMAKE_CURRENT_SOURCE_DIR}/unknown_wind_profile.yaml ${args_${program}})
  set_tests_properties("coupling: a case file with an unknown wind.profile is refused by ${program}, naming the key and the choices"
                       PROPERTIES LABELS "regression;coupling" TIMEOUT 30
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
add_test(NAME "coupling: a case file whose boundary names a group its geometry file lacks is refused, naming file and groups"
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh
                 "ship_bad_group.yaml:15.*'superstructure'.*lha.geo has the groups deck, hull, island"
                 $<TARGET_FILE:rotorship-case-doc> --check ${CMAKE_CURRENT_SOURCE_DIR}/ship_bad_group.yaml)
set_tests_properties("coupling: a case file whose boundary names a group its geometry file lacks is refused, naming file and groups"
  PROPERTIES LABELS "regression;coupling" TIMEOUT 30)
