# rotorship-bench-coupling --dir DIR: round-trip latency of the file exchange
# with the realistic payload, and the CPU a waiting side uses.
add_executable(rotorship-bench-coupling bench_coupling.cpp)
target_link_libraries(rotorship-bench-coupling PRIVATE rotorship_protocol_payload CLI11::CLI11)
