rotorship_add_catch_test(test_cfd_source_disk_integrals
  SOURCES test_disk_integrals.cpp
  LIBS rotorship_cfd_source rotorship_cfd_mesh
  LABELS verification cfd_source)

# Needs the solver library (cfd/flow) to drive the disk.
rotorship_add_catch_test(test_cfd_source_verification
  SOURCES test_disk_wake.cpp
  LIBS rotorship_cfd_source rotorship_cfd_flow
  LABELS verification cfd_source)
