# Flow state at arbitrary points across ranks (coupling, probes, slices, airwake lattice).
add_library(rotorship_cfd_sample point_sampler.cpp)
target_include_directories(rotorship_cfd_sample PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_sample PUBLIC rotorship_cfd_flow)
