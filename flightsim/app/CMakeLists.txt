add_executable(rotorship-flightsim main.cpp)
target_link_libraries(rotorship-flightsim PRIVATE rotorship_flightsim_io CLI11::CLI11)

add_executable(rotorship-validate-flightsim validate_main.cpp)
target_link_libraries(rotorship-validate-flightsim PRIVATE rotorship_flightsim_model)
