rotorship_add_catch_test(rotorship_unit_protocol
  SOURCES test_crc32.cpp test_flag.cpp test_formats.cpp test_files.cpp test_participant.cpp
  LIBS rotorship_protocol_payload
  LABELS unit protocol)
