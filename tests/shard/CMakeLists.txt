# Splitting a run into shards and merging them: the pure plan (graphrun's library), byte-identical merged
# outputs through graphrun, texgraph-slurm's plan, and the whole thing on a local Slurm cluster.
add_executable(test_shard_plan shard_plan_test.cpp)
target_link_libraries(test_shard_plan PRIVATE graphrun_report GTest::gtest GTest::gtest_main)
target_compile_options(test_shard_plan PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(test_shard_plan PRIVATE TEXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_shard_plan DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "shard")

# About 20-35 s (graphrun starts in about 0.4 s; once, not again under ASan): shards on two shipped graphs,
# every output compared with cmp.
add_test(NAME shard_merge_bytes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shard_merge_test.sh $<TARGET_FILE:graphrun>)
set_tests_properties(shard_merge_bytes PROPERTIES TIMEOUT 300 LABELS "shard;asan_slow")

add_test(NAME slurm_plan COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_plan_test.py
  ${PROJECT_SOURCE_DIR}/tools/slurm)
set_tests_properties(slurm_plan PROPERTIES TIMEOUT 60 LABELS "shard;slurm")

# About 70-90 s: starts munged, slurmctld and slurmd on localhost (local_cluster.sh), runs a
# 4-shard graph with a killed-then-retried task, the same graph in 1, 2 and 7 shards beside a failing row,
# and a 3-row manifest through texgraph-slurm. Skips (77) only
# when the Slurm or munge binaries are absent; tools/install-test-deps.sh installs them.
add_test(NAME slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh
  $<TARGET_FILE:graphrun> ${PROJECT_SOURCE_DIR}/tools/slurm/texgraph-slurm)
set_tests_properties(slurm_cluster PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77 LABELS "slurm;slow;asan_slow" RUN_SERIAL TRUE)
