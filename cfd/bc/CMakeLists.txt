# Boundary conditions, one class per type, each bound to a named patch.
add_library(rotorship_cfd_bc
  boundary_condition.cpp
  slip_wall.cpp
  far_field.cpp
)
target_include_directories(rotorship_cfd_bc PUBLIC ${PROJECT_SOURCE_DIR})
