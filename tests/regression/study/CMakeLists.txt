# The one-way database after the two-way run's spin-up (cfd.airwake_database.after_trim).
add_test(NAME "study: the one-way database starts at the two-way run's spun-up time (bit-equal frames)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_database_spin_up.sh ${ROTORSHIP_MPIEXEC} --
                 $<TARGET_FILE:rotorship-cfd> ${PROJECT_SOURCE_DIR}/cases/hangar-coupled/tiny.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/spin_up)
set_tests_properties("study: the one-way database starts at the two-way run's spun-up time (bit-equal frames)"
  PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
  LABELS "regression;study" PROCESSORS 2 TIMEOUT 180)
