# Scale-out (docs/cluster.md): the Slurm script emitter, a sharded sweep through GNU parallel
# and the emitted scripts (run by bash as Slurm would), and a real one-node Slurm cluster
# (root only; skipped otherwise). Every test has the label `scale` (ctest -L scale).
add_executable(rtplan_slurm_script_test slurm_script_test.cpp)
rtplan_target_defaults(rtplan_slurm_script_test)
target_link_libraries(rtplan_slurm_script_test PRIVATE rtplan::experiments GTest::gmock_main)
add_test(NAME scale.slurm_script COMMAND rtplan_slurm_script_test)

# Prints a trials.jsonl sorted by key without CPU fields, for byte comparisons of sweeps.
add_executable(rtplan_canonical_trials canonical_trials.cpp)
rtplan_target_defaults(rtplan_canonical_trials)
target_link_libraries(rtplan_canonical_trials PRIVATE rtplan::experiments)

set(scaleArgs $<TARGET_FILE:rtplan> $<TARGET_FILE:rtplan_canonical_trials>
    ${CMAKE_CURRENT_SOURCE_DIR}/tiny_suite.json)
add_test(NAME scale.parallel_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_shards_test.sh ${scaleArgs})
add_test(NAME scale.slurm_emit
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_emit_test.sh ${scaleArgs})
add_test(NAME scale.slurm_cluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh ${scaleArgs})
set_tests_properties(scale.slurm_script scale.parallel_shards scale.slurm_emit
                     PROPERTIES LABELS scale TIMEOUT 300)
# 77: not root, or Slurm (slurm-wlm, munge) is not installed.
set_tests_properties(scale.slurm_cluster PROPERTIES LABELS scale TIMEOUT 400 SKIP_RETURN_CODE 77)
