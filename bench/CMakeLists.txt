# Benchmarks are programs, never timed tests. Each component owns a folder.
add_subdirectory(coupling)
add_subdirectory(cfd)
add_subdirectory(flightsim)
