rotorship_add_catch_test(test_cfd_source_unit
  SOURCES test_bemt.cpp test_actuator_disk.cpp test_blade_segments.cpp
  LIBS rotorship_cfd_source rotorship_cfd_mesh
  LABELS unit cfd_source)
