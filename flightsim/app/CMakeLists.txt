add_executable(rotorship-flightsim main.cpp)
target_link_libraries(rotorship-flightsim PRIVATE rotorship_flightsim_io CLI11::CLI11)
target_compile_definitions(rotorship-flightsim PRIVATE ROTORSHIP_SOURCE_DIR="${ROTORSHIP_SOURCE_DIR}")

add_executable(rotorship-validate-flightsim validate_main.cpp)
target_link_libraries(rotorship-validate-flightsim PRIVATE rotorship_flightsim_model)
