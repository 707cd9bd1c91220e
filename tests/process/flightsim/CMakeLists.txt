# Two-way coupling of rotorship-flightsim against a fake CFD peer (real processes).
add_executable(rotorship_flightsim_fake_cfd_peer fake_cfd_peer.cpp)
target_link_libraries(rotorship_flightsim_fake_cfd_peer PRIVATE rotorship_flightsim_io rotorship_protocol)
add_test(NAME "flightsim: a two-way run of rotorship-flightsim against a fake CFD peer (real processes)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-flightsim>
                 $<TARGET_FILE:rotorship_flightsim_fake_cfd_peer> ${CMAKE_CURRENT_SOURCE_DIR}/two_way_hover.yaml)
set_tests_properties("flightsim: a two-way run of rotorship-flightsim against a fake CFD peer (real processes)" PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
add_executable(rotorship_flightsim_make_airwake_db make_airwake_db.cpp)
target_link_libraries(rotorship_flightsim_make_airwake_db PRIVATE rotorship_airwake)
add_test(NAME "flightsim: a one-way run of rotorship-flightsim through an airwake database"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_one_way.sh $<TARGET_FILE:rotorship-flightsim>
                 $<TARGET_FILE:rotorship_flightsim_make_airwake_db> ${CMAKE_CURRENT_SOURCE_DIR}/one_way_hangar.yaml)
set_tests_properties("flightsim: a one-way run of rotorship-flightsim through an airwake database" PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
# rotorship-bench-flightsim's argument handling (these runs stop before the benchmark)
add_test(NAME "flightsim: rotorship-bench-flightsim --help prints its usage" COMMAND rotorship-bench-flightsim --help)
set_tests_properties("flightsim: rotorship-bench-flightsim --help prints its usage" PROPERTIES LABELS "flightsim;process"
                     PASS_REGULAR_EXPRESSION "usage: rotorship-bench-flightsim \\[--yawed-flow\\] \\[SECONDS\\] \\[REPEATS\\]")
foreach(bad "abc" "1;0" "--fast" "1;2;3" "0")
  string(REPLACE ";" " " name "${bad}")
  add_test(NAME "flightsim: rotorship-bench-flightsim refuses the arguments '${name}'"
           COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh "rotorship-bench-flightsim: .*usage:"
                   $<TARGET_FILE:rotorship-bench-flightsim> ${bad})
  set_tests_properties("flightsim: rotorship-bench-flightsim refuses the arguments '${name}'" PROPERTIES LABELS "flightsim;process")
endforeach()
