# rotorship-flightsim (UH-60A). One folder per sub-model.
foreach(sub math data body rotor tailrotor airframe inflow gust trim pilot io app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
