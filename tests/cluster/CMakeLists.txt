# scripts/cluster-character on a one-node Slurm cluster brought up and down by the test (skipped, with its
# reason, where there is no root or no Slurm).
add_test(NAME cluster/character COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run ${PROJECT_BINARY_DIR}/bin)
set_tests_properties(cluster/character PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77)
