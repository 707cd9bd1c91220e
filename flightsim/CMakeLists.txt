# rotorship-flightsim (UH-60A). One folder per sub-model; one library holds them.
add_library(rotorship_flightsim_model STATIC
  math/table.cpp
  data/uh60a_data.cpp
  rotor/control_mixing.cpp
  rotor/main_rotor.cpp
  rotor/hover_bemt.cpp
  inflow/pitt_peters.cpp
  tailrotor/bailey_tail_rotor.cpp
  airframe/fuselage.cpp
  airframe/tail_surface.cpp
  gust/air_velocity_field.cpp
  model/uh60a_model.cpp
  trim/trim.cpp
  model/simulation.cpp
  pilot/pilot_model.cpp
  io/history_writer.cpp
  io/loads_message.cpp
)
target_include_directories(rotorship_flightsim_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_flightsim_model PUBLIC Eigen3::Eigen yaml-cpp rotorship_units)
target_compile_definitions(rotorship_flightsim_model PRIVATE ROTORSHIP_SOURCE_DIR="${ROTORSHIP_SOURCE_DIR}")

# the case-file reading needs coupling/case (rotorship_case)
add_library(rotorship_flightsim_io STATIC io/flightsim_keys.cpp)
target_link_libraries(rotorship_flightsim_io PUBLIC rotorship_flightsim_model rotorship_case)
if(TARGET rotorship_protocol)
  target_sources(rotorship_flightsim_io PRIVATE io/sim_checkpoint.cpp)
  target_link_libraries(rotorship_flightsim_io PUBLIC rotorship_protocol)
  target_compile_definitions(rotorship_flightsim_io PUBLIC ROTORSHIP_HAVE_PROTOCOL=1)
endif()
if(TARGET rotorship_airwake)
  target_link_libraries(rotorship_flightsim_io PUBLIC rotorship_airwake)
  target_compile_definitions(rotorship_flightsim_io PUBLIC ROTORSHIP_HAVE_AIRWAKE=1)
endif()

foreach(sub app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
