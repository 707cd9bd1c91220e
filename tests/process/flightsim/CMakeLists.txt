# Two-way coupling of rotorship-flightsim against a fake CFD peer (real processes).
if(TARGET rotorship_protocol)
  add_executable(rotorship_flightsim_fake_cfd_peer fake_cfd_peer.cpp)
  target_link_libraries(rotorship_flightsim_fake_cfd_peer PRIVATE rotorship_flightsim_io rotorship_protocol)
  add_test(NAME flightsim.process.two_way_fake_cfd
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-flightsim>
                   $<TARGET_FILE:rotorship_flightsim_fake_cfd_peer> ${CMAKE_CURRENT_SOURCE_DIR}/two_way_hover.yaml)
  set_tests_properties(flightsim.process.two_way_fake_cfd PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
endif()
if(TARGET rotorship_airwake)
  add_executable(rotorship_flightsim_make_airwake_db make_airwake_db.cpp)
  target_link_libraries(rotorship_flightsim_make_airwake_db PRIVATE rotorship_airwake)
  add_test(NAME flightsim.process.one_way_airwake
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_one_way.sh $<TARGET_FILE:rotorship-flightsim>
                   $<TARGET_FILE:rotorship_flightsim_make_airwake_db> ${CMAKE_CURRENT_SOURCE_DIR}/one_way_hangar.yaml)
  set_tests_properties(flightsim.process.one_way_airwake PROPERTIES TIMEOUT 60 LABELS "flightsim;process")
endif()
