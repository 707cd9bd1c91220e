# The CFD's half of the two-way coupled run (rank 0 talks to the flight
# simulation through coupling/protocol; every rank steps the flow), a mode of
# rotorship-cfd's time loop.
add_library(rotorship_cfd_coupled cfd_exchange.cpp two_way_run.cpp)
target_include_directories(rotorship_cfd_coupled PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_coupled PUBLIC rotorship_cfd_sample rotorship_cfd_source rotorship_cfd_io rotorship_protocol)
