# The two programs coupled for real: rotorship-cfd (2 ranks) and
# rotorship-flightsim through one exchange directory.
add_test(NAME "coupled: two-way run of rotorship-cfd (2 ranks) and rotorship-flightsim, 5 steps"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: two-way run of rotorship-cfd (2 ranks) and rotorship-flightsim, 5 steps"
                     PROPERTIES TIMEOUT 240 LABELS "process;coupled" PROCESSORS 2)
# The LHA of cases/ship-lha (its geometry file's mesh, the ship's wind) hovering over spot 8 in
# 30 kt: the first step's thrust within 0.1 % of the trim's mean (measured: 0.02 %).
add_test(NAME "coupled: two-way run over the LHA's spot 8 (cases/ship-lha/tiny.yaml), 5 steps"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${PROJECT_SOURCE_DIR}/cases/ship-lha/tiny.yaml 1e-3)
set_tests_properties("coupled: two-way run over the LHA's spot 8 (cases/ship-lha/tiny.yaml), 5 steps"
                     PROPERTIES TIMEOUT 240 LABELS "process;coupled" PROCESSORS 2)
# The SFS2 hover of cases/ship-sfs2 (its geometry file's mesh with the fast numerics: CFL 1.8,
# ssp-rk4-3, the step-length mesh) over the deck in a 40 kt headwind: the first step's thrust
# within 0.1 % of the trim's mean (measured: 0.05 %).
add_test(NAME "coupled: two-way hover over the SFS2's deck (cases/ship-sfs2/tiny-hover.yaml), 5 steps"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${PROJECT_SOURCE_DIR}/cases/ship-sfs2/tiny-hover.yaml 1e-3)
set_tests_properties("coupled: two-way hover over the SFS2's deck (cases/ship-sfs2/tiny-hover.yaml), 5 steps"
                     PROPERTIES TIMEOUT 240 LABELS "process;coupled" PROCESSORS 2)
# A positivity failure in the same run: failure checkpoint, cause, the peer told through exit.cfd.
add_test(NAME "coupled: a positivity failure of a two-way run stops both programs with the cell and a checkpoint"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way_failure.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: a positivity failure of a two-way run stops both programs with the cell and a checkpoint"
                     PROPERTIES TIMEOUT 120 LABELS "process;coupled" PROCESSORS 2)

# Who may write the exchange directory (coupling/PROTOCOL.md, "Who may write here").
add_test(NAME "coupled: rotorship-session create makes the exchange directory 0700 under umask 000"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/session_umask.sh $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: rotorship-session create makes the exchange directory 0700 under umask 000"
                     PROPERTIES TIMEOUT 30 LABELS "process;coupled")
set(open_exchange ${PROJECT_SOURCE_DIR}/tests/expect_refused.sh)
set(programs $<TARGET_FILE:rotorship-cfd> $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
             ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
foreach(side cfd flightsim)
  add_test(NAME "coupled: rotorship-${side} refuses a 0777 exchange directory, naming its mode, owner and the chmod"
           COMMAND ${open_exchange}
                   "exchange directory /[^ ]*/exchange has mode 0777 [(]drwxrwxrwx[)], owner [^ ]+ [(]uid [0-9]+[)], group [^:]*: every user may write it, and anyone who can write there can plant loads or velocities in the run; fix it with: chmod go-w /[^ ]*/exchange"
                   ${CMAKE_CURRENT_SOURCE_DIR}/open_exchange.sh world ${side} ${programs})
  add_test(NAME "coupled: rotorship-${side} refuses a group-writable exchange directory without coupling.shared_group"
           COMMAND ${open_exchange}
                   "exchange directory /[^ ]*/exchange has mode 0770 .* may write it, .*fix it with: chmod g-w /[^ ]*/exchange .*coupling.shared_group"
                   ${CMAKE_CURRENT_SOURCE_DIR}/open_exchange.sh group ${side} ${programs})
  set_tests_properties("coupled: rotorship-${side} refuses a 0777 exchange directory, naming its mode, owner and the chmod"
                       "coupled: rotorship-${side} refuses a group-writable exchange directory without coupling.shared_group"
                       PROPERTIES TIMEOUT 120 LABELS "process;coupled")
endforeach()
add_test(NAME "coupled: with coupling.shared_group, rotorship-cfd (root) and rotorship-flightsim (nobody) run the tiny two-way case through a 0770 group directory"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_shared_group.sh ${programs} ${PROJECT_SOURCE_DIR})
set_tests_properties("coupled: with coupling.shared_group, rotorship-cfd (root) and rotorship-flightsim (nobody) run the tiny two-way case through a 0770 group directory"
                     PROPERTIES TIMEOUT 240 LABELS "process;coupled" PROCESSORS 2 SKIP_RETURN_CODE 77)
# Reproducible from nothing: two runs, each meshing afresh, write the same files.
add_test(NAME "coupled: the tiny two-way case run twice from nothing writes identical history.csv and probes.csv"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way_twice.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: the tiny two-way case run twice from nothing writes identical history.csv and probes.csv"
                     PROPERTIES TIMEOUT 300 LABELS "process;coupled" PROCESSORS 2)

# The launch-script pair (tools/launch-cfd, tools/launch-flightsim) on the Slurm
# path, dry: what each batch script runs.
add_test(NAME "coupled: the launch scripts' Slurm batch scripts (dry run)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_launch_scripts.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: the launch scripts' Slurm batch scripts (dry run)"
                     PROPERTIES TIMEOUT 60 LABELS "process;coupled")

# The one command on a real Slurm: a single-node Slurm started as root in a
# temporary directory (local_slurm.sh), the tiny case through
# `tools/rotorship run --slurm --wait`; skipped (77) where the daemons cannot run.
add_test(NAME "coupled: tools/rotorship run --slurm under a real single-node Slurm, tiny case end to end"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_slurm.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: tools/rotorship run --slurm under a real single-node Slurm, tiny case end to end"
                     PROPERTIES TIMEOUT 240 LABELS "process;coupled;slurm" PROCESSORS 2 SKIP_RETURN_CODE 77)

# coupling.startup_timeout reaches both programs and counts from each one's start.
add_test(NAME "coupled: coupling.startup_timeout stops each program alone on its exchange, counted from its start"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_startup_timeout.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: coupling.startup_timeout stops each program alone on its exchange, counted from its start"
                     PROPERTIES TIMEOUT 120 LABELS "process;coupled")

# A side that fails before it joins (a case error after the session exists)
# stops its peer at once, with its reason, not after startup_timeout.
add_test(NAME "coupled: a case error before joining stops the peer at once with its reason (both directions)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_failure_before_joining.sh $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml)
set_tests_properties("coupled: a case error before joining stops the peer at once with its reason (both directions)"
                     PROPERTIES TIMEOUT 180 LABELS "process;coupled")

# Kill and resume: one side killed with SIGKILL after step 5 of 12,
# resumed by `tools/rotorship run CASE --restart RUN_DIR` from step 4, the
# latest both sides checkpointed; compared with the uninterrupted run. At the
# same rank count the resumed run repeats the same arithmetic: bit for bit
# (tolerance 0). Resumed on 2 ranks from a 1-rank checkpoint, the 2-rank
# partition sums the rotor sources' weights and the residual's reductions in
# another order: the last bits differ (measured 1.8e-13 of each variable's
# largest magnitude in the final flow, 2.5e-14 relative in the flight state,
# after 8 steps; an uninterrupted 2-rank run differs from the 1-rank one by
# 2.6e-13 and 4.6e-14 after 12): tolerance 1e-10, far below anything physical
# and far above round-off. The uninterrupted runs are made once (fixture).
# SIGTERM instead: the signalled side stops at its next safe point,
# the other with it, both checkpoint the same coupling step (5 or 6) and exit
# non-zero with the cause and the step in their exit files; the run resumes there.
set(restart_ref ${CMAKE_BINARY_DIR}/restart-reference)
add_test(NAME "coupled: the uninterrupted two-way runs the kill-and-resume tests compare with (1 and 2 ranks)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way_restart.sh reference ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml ${restart_ref} 1 2)
set_tests_properties("coupled: the uninterrupted two-way runs the kill-and-resume tests compare with (1 and 2 ranks)"
                     PROPERTIES TIMEOUT 300 LABELS "process;coupled;restart" PROCESSORS 2
                                FIXTURES_SETUP restart_reference)
foreach(variant "1;1;1;cfd;0;KILL" "2;2;2;flightsim;0;KILL" "1;1;2;cfd;1e-10;KILL" "1;1;1;cfd;0;TERM"
                "2;2;2;flightsim;0;TERM")
  list(GET variant 0 ref)
  list(GET variant 1 first)
  list(GET variant 2 again)
  list(GET variant 3 side)
  list(GET variant 4 tol)
  list(GET variant 5 sig)
  set(name "coupled: stop the ${side} (SIG${sig}) of a ${first}-rank two-way run and resume on ${again} rank(s): equal to the uninterrupted ${ref}-rank run (tolerance ${tol})")
  add_test(NAME "${name}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way_restart.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml ${restart_ref} ${ref} ${first} ${again} ${side}
                   ${tol} ${sig})
  set_tests_properties("${name}" PROPERTIES TIMEOUT 300 LABELS "process;coupled;restart" PROCESSORS 2
                                            FIXTURES_REQUIRED restart_reference)
endforeach()
add_test(NAME "coupled: restart refusals: another case, a step only one side has, two runs, another parent run, a standalone or truncated checkpoint"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_two_way_restart_refusals.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/tiny_two_way.yaml $<TARGET_FILE:rotorship-cfd>
                 $<TARGET_FILE:rotorship-flightsim> $<TARGET_FILE:rotorship-session>)
set_tests_properties("coupled: restart refusals: another case, a step only one side has, two runs, another parent run, a standalone or truncated checkpoint"
                     PROPERTIES TIMEOUT 200 LABELS "process;coupled;restart" PROCESSORS 2)
