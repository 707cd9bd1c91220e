rotorship_add_catch_test(rotorship_unit_protocol
  SOURCES test_crc32.cpp test_flag.cpp test_formats.cpp test_files.cpp test_participant.cpp test_access.cpp
  LIBS rotorship_protocol_payload
  LABELS unit)

# The airwake database lives in coupling/airwake; its tests sit here (the
# tests tree has no airwake component folder).
rotorship_add_catch_test(rotorship_unit_airwake
  SOURCES test_airwake.cpp
  LIBS rotorship_airwake
  LABELS unit)

rotorship_add_catch_test(rotorship_unit_protocol_case
  SOURCES test_case_options.cpp
  LIBS rotorship_protocol_case
  LABELS unit)
