# MPI behind one communicator object, METIS partitioning, mesh scatter, halos.
add_library(rotorship_cfd_parallel
  communicator.cpp
  dual_graph.cpp
  partition.cpp
  local_mesh.cpp
  halo_exchange.cpp
)
target_include_directories(rotorship_cfd_parallel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_cfd_parallel PUBLIC MPI::MPI_CXX METIS::METIS rotorship_cfd_mesh)
