# The one-way airwake database: velocities on a lattice, frames evenly spaced
# in time; the CFD writes it, the flight simulation interpolates it.
add_library(rotorship_airwake STATIC airwake_database.cpp airwake_writer.cpp)
target_include_directories(rotorship_airwake PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorship_airwake PUBLIC rotorship_protocol)
