# What `cmake --install build --prefix P` puts in P: the programs in P/bin and
# the files they read at run time in P/share/rotorship, found from the program's
# own path (coupling/resources/shared_data.hpp). The build tree gets the same
# share/rotorship layout as links to the sources, so a program run from the
# build tree finds them the same way.

# Shipped files, relative to the source tree (and to share/rotorship).
set(ROTORSHIP_SHARED_FILES
  flightsim/data/uh60a
  flightsim/io/plot_history.py
)
foreach(item ${ROTORSHIP_SHARED_FILES})
  get_filename_component(parent ${item} DIRECTORY)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/rotorship/${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${item} ${CMAKE_BINARY_DIR}/share/rotorship/${item} SYMBOLIC)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/${item})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${item} DESTINATION share/rotorship/${parent})
  else()
    install(FILES ${PROJECT_SOURCE_DIR}/${item} DESTINATION share/rotorship/${parent})
  endif()
endforeach()

install(TARGETS
  rotorship-cfd
  rotorship-flightsim
  rotorship-session
  rotorship-mesh
  rotorship-bemt
  rotorship-case-doc
  rotorship-validate-flightsim
  RUNTIME DESTINATION bin)
