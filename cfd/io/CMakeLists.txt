# Output: VTU/PVTU snapshots, plane slices (CSV, VTK), probe histories, checkpoints.
add_library(rotorship_cfd_io
  vtu_writer.cpp
  checkpoint.cpp
  step_checkpoint.cpp
  plane_slice.cpp
  probe_recorder.cpp
)
target_include_directories(rotorship_cfd_io PUBLIC ${PROJECT_SOURCE_DIR})
# rotorship_protocol: output folders are made as protocol::make_output_directory says (not writable by others).
target_link_libraries(rotorship_cfd_io PUBLIC rotorship_cfd_sample rotorship_protocol)
