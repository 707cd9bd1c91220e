add_library(rotorship_cfd_mesh
  box_mesh.cpp
)
target_include_directories(rotorship_cfd_mesh PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_mesh PUBLIC rotorship_coupling)
