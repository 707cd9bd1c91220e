rotorship_add_catch_test(test_flightsim_verification
  SOURCES test_integrator_order.cpp
  LIBS rotorship_flightsim_model
  LABELS verification flightsim)
