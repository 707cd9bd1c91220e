# Benchmarks are programs, never timed tests. Each component owns a folder.
foreach(component coupling protocol cfd cfd_mesh cfd_source flightsim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
