# Programs behind the tools/ scripts.
# Links both programs' key declarations: a tool, so the rule that cfd/ and
# flightsim/ never include each other still holds.
add_executable(rotorship-case-doc case_doc/case_doc_main.cpp)
target_link_libraries(rotorship-case-doc PRIVATE rotorship_cfd_app rotorship_flightsim_io CLI11::CLI11)
