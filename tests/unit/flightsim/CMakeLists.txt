rotorship_add_catch_test(test_flightsim_unit
  SOURCES test_tables_and_data.cpp test_model.cpp test_trim_and_pilot.cpp test_case_keys.cpp test_two_way_tail.cpp
          test_aircraft_layout.cpp test_approach_pilot.cpp test_history_writer.cpp
          test_history_reference.cpp
  LIBS rotorship_flightsim_io
  LABELS unit flightsim)
rotorship_add_catch_test(test_flightsim_airwake
  SOURCES test_airwake_field.cpp
  LIBS rotorship_flightsim_io rotorship_airwake
  LABELS unit flightsim)
rotorship_add_catch_test(test_flightsim_checkpoint
  SOURCES test_sim_checkpoint.cpp
  LIBS rotorship_flightsim_io
  LABELS unit flightsim)
