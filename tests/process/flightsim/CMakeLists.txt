# Two-way coupling of rotorship-flightsim against a fake CFD peer (real processes).
add_executable(rotorship_flightsim_fake_cfd_peer fake_cfd_peer.cpp)
target_link_libraries(rotorship_flightsim_fake_cfd_peer PRIVATE rotorship_flightsim_io rotorship_protocol)
add_test(NAME flightsim.process.two_way_fake_cfd
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-flightsim>
                 $<TARGET_FILE:rotorship_flightsim_fake_cfd_peer> ${CMAKE_CURRENT_SOURCE_DIR}/two_way_hover.yaml)
set_tests_properties(flightsim.process.two_way_fake_cfd PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
add_executable(rotorship_flightsim_make_airwake_db make_airwake_db.cpp)
target_link_libraries(rotorship_flightsim_make_airwake_db PRIVATE rotorship_airwake)
add_test(NAME flightsim.process.one_way_airwake
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_one_way.sh $<TARGET_FILE:rotorship-flightsim>
                 $<TARGET_FILE:rotorship_flightsim_make_airwake_db> ${CMAKE_CURRENT_SOURCE_DIR}/one_way_hangar.yaml)
set_tests_properties(flightsim.process.one_way_airwake PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
# rotorship-bench-flightsim's argument handling (these runs stop before the benchmark)
add_test(NAME flightsim.process.bench_help COMMAND rotorship-bench-flightsim --help)
set_tests_properties(flightsim.process.bench_help PROPERTIES LABELS "flightsim;process"
                     PASS_REGULAR_EXPRESSION "usage: rotorship-bench-flightsim \\[--yawed-flow\\] \\[SECONDS\\] \\[REPEATS\\]")
foreach(bad "abc" "1;0" "--fast" "1;2;3" "0")
  string(MAKE_C_IDENTIFIER "${bad}" name)
  add_test(NAME flightsim.process.bench_rejects_${name}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh "rotorship-bench-flightsim: .*usage:"
                   $<TARGET_FILE:rotorship-bench-flightsim> ${bad})
  set_tests_properties(flightsim.process.bench_rejects_${name} PROPERTIES LABELS "flightsim;process")
endforeach()
