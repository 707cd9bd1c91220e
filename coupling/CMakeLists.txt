# The library both programs link. Sub-parts, one folder each:
#   units/     SI conversion factors and the quantity parser ("16 kt")
#   case/      the case-file schema, reader and its error reports
#   protocol/  the exchange directory, flags, atomic files, messages, liveness
#   airwake/   the one-way airwake database: lattice of velocities in time (CFD writes, flight sim reads)
# coupling/ includes neither cfd/ nor flightsim/.
foreach(sub units case protocol airwake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

add_library(rotorship_coupling INTERFACE)
foreach(lib rotorship_units rotorship_case rotorship_protocol rotorship_airwake)
  if(TARGET ${lib})
    target_link_libraries(rotorship_coupling INTERFACE ${lib})
  endif()
endforeach()
