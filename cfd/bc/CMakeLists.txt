# Boundary conditions, one class per type, each bound to a named patch; the
# registry of the types a case file may name, with their keys.
add_library(rotorship_cfd_bc
  boundary_condition.cpp
  slip_wall.cpp
  far_field.cpp
  boundary_registry.cpp
  builtin_boundary_conditions.cpp
)
target_include_directories(rotorship_cfd_bc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_bc PUBLIC rotorship_case rotorship_wind)
