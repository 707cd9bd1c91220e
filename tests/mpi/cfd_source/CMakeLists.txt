add_executable(test_cfd_source_mpi test_rotor_sources_mpi.cpp)
target_link_libraries(test_cfd_source_mpi PRIVATE rotorship_cfd_source rotorship_cfd_mesh MPI::MPI_CXX)
rotorship_add_mpi_test("cfd_source: rotor sources split across ranks equal the serial ones, 1 rank" test_cfd_source_mpi 1)
rotorship_add_mpi_test("cfd_source: rotor sources split across ranks equal the serial ones, 2 ranks" test_cfd_source_mpi 2)
set_tests_properties("cfd_source: rotor sources split across ranks equal the serial ones, 1 rank"
                     "cfd_source: rotor sources split across ranks equal the serial ones, 2 ranks"
                     PROPERTIES LABELS "mpi;cfd_source")
