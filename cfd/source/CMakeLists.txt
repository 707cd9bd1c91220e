# rotorship_cfd_source: the rotor momentum sources (paper eqs. 4-6) and the
# standalone blade-element momentum theory they are checked against.
add_library(rotorship_cfd_source
  rotor_frame.cpp
  rotor_loads.cpp
)
target_include_directories(rotorship_cfd_source PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_source PUBLIC rotorship_coupling fmt::fmt spdlog::spdlog)

# The case-file part (declare_rotor_source_keys, make_rotor_sources) needs
# the lead's reader (rotorship_case); it is added with its implementation.
