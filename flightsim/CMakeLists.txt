# rotorship-flightsim (UH-60A). One folder per sub-model; one library holds them.
add_library(rotorship_flightsim_model STATIC
  math/table.cpp
  data/uh60a_data.cpp
  rotor/control_mixing.cpp
  rotor/airfoil.cpp
  rotor/main_rotor.cpp
  inflow/pitt_peters.cpp
  tailrotor/bailey_tail_rotor.cpp
  airframe/fuselage.cpp
  airframe/tail_surface.cpp
  gust/air_velocity_field.cpp
  model/uh60a_model.cpp
  trim/trim.cpp
)
target_include_directories(rotorship_flightsim_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_flightsim_model PUBLIC Eigen3::Eigen yaml-cpp rotorship_units)
target_compile_definitions(rotorship_flightsim_model PRIVATE ROTORSHIP_SOURCE_DIR="${ROTORSHIP_SOURCE_DIR}")

foreach(sub pilot io app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
