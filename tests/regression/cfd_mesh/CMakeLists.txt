# The mesh of a shipped case is a function of the case file: two meshings in
# two empty cache folders, on 1 thread and on every core, write the same bytes.
add_test(NAME "cfd_mesh: the 100 ft hangar case meshes to the same file on 1 thread and on every core"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_mesh_twice.sh $<TARGET_FILE:rotorship-mesh>
                 ${PROJECT_SOURCE_DIR}/cases/hangar-coupled/hover-100ft.yaml)
set_tests_properties("cfd_mesh: the 100 ft hangar case meshes to the same file on 1 thread and on every core"
                     PROPERTIES TIMEOUT 120 LABELS "regression;cfd_mesh")
