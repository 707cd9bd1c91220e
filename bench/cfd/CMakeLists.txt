# rotorship-bench-cfd: throughput of the second-order RK3 step, memory per cell, triad bandwidth.
add_executable(rotorship-bench-cfd bench_cfd.cpp)
target_link_libraries(rotorship-bench-cfd PRIVATE rotorship_cfd_flow)
