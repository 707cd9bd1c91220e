# tests/<kind>/<component>/: each folder owns its CMakeLists.txt.
#   unit          seconds each, one concern each
#   mpi           separate executables under mpirun (partitioned == serial)
#   process       real processes talking through the exchange directory
#   verification  measured order of accuracy, conservation, exact solutions
#   regression    end-to-end runs: physical bounds, restart bit-equality, file formats
foreach(kind unit mpi process verification regression)
  foreach(component coupling protocol cfd cfd_mesh cfd_source flightsim coupled)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/${component}/CMakeLists.txt)
      add_subdirectory(${kind}/${component})
    endif()
  endforeach()
endforeach()
