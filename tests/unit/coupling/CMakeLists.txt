rotorship_add_catch_test(test_case_file
  SOURCES test_units.cpp test_case_file.cpp test_ship_keys.cpp
  LIBS rotorship_case
  LABELS unit)
rotorship_add_catch_test(test_wind_profile
  SOURCES test_wind_profile.cpp
  LIBS rotorship_wind
  LABELS unit)
