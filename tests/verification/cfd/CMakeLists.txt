rotorship_add_catch_test(test_cfd_verification
  SOURCES test_conservation.cpp test_accuracy.cpp test_low_mach.cpp test_time_integrator.cpp
  LIBS rotorship_cfd_flow
  LABELS verification cfd)
