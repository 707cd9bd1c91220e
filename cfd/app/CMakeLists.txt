# rotorship-cfd: the solver program, and its case keys (declare_cfd_keys).
if(TARGET rotorship_case)
  add_library(rotorship_cfd_app cfd_keys.cpp case_setup.cpp)
  target_include_directories(rotorship_cfd_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(rotorship_cfd_app PUBLIC rotorship_cfd_io rotorship_cfd_mesh rotorship_case)
  if(TARGET rotorship_cfd_source)
    target_link_libraries(rotorship_cfd_app PUBLIC rotorship_cfd_source)
    target_compile_definitions(rotorship_cfd_app PUBLIC ROTORSHIP_HAVE_ROTOR_SOURCES)
  endif()

  add_executable(rotorship-cfd main.cpp)
  target_link_libraries(rotorship-cfd PRIVATE rotorship_cfd_app CLI11::CLI11)
endif()
