# The study's metrics on synthetic histories with known answers, and `tools/rotorship compare` on synthetic
# study folders (Python; the runner's own interpreter).
add_test(NAME "study: metrics on synthetic histories (RMS, band power, time grids) and the compare table"
         COMMAND /usr/bin/python3 -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR} -p "test_*.py")
set_tests_properties("study: metrics on synthetic histories (RMS, band power, time grids) and the compare table"
                     PROPERTIES TIMEOUT 60 LABELS "unit;study")

# tools/runner/sfs2_airwake.py (cases/ship-sfs2): the reattachment length and recirculation footprint on
# synthetic slices with known answers, and the command on the SFS2 case file (needs rotorship-case-doc).
add_test(NAME "study: SFS2 airwake analysis finds a known reattachment point and recirculation footprint"
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sfs2_airwake_test.py)
set_tests_properties("study: SFS2 airwake analysis finds a known reattachment point and recirculation footprint"
                     PROPERTIES TIMEOUT 300 LABELS "unit;study" ENVIRONMENT "ROTORSHIP_BUILD_DIR=${CMAKE_BINARY_DIR}")
