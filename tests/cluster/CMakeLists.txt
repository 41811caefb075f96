# Sweeps on a Slurm cluster (label cluster): .ci/test starts a single-node
# cluster on the machine (.ci/slurm-up) and runs these; without a cluster
# they are skipped.
add_test(NAME cluster.slurm_sweep_matches_local
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:rowsim>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_sweep)
set_tests_properties(cluster.slurm_sweep_matches_local PROPERTIES
                     LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE)
