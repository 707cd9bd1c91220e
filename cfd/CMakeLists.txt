# rotorship-cfd. Sub-libraries, one per folder; the solver's own folders
# (flow, flux, bc, time, parallel, io, app) are added below as they appear.
foreach(sub mesh parallel flux flow bc source time sample io coupled app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
