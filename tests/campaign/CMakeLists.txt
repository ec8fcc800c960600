# Campaign tests (label `campaign`): shard/merge equality for every bench, bad shard input,
# GNU parallel over 4 local shards, a real single-node Slurm cluster (skipped with its reason,
# exit 77, when it cannot be brought up) and OMPL's own benchmark statistics on our logs.
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})
# The shard split and the shard file, in process.
add_executable(test_campaign ${_dir}/test_shards.cpp)
target_link_libraries(test_campaign PRIVATE morphplan_bench GTest::gtest GTest::gtest_main morphplan_warnings)
target_include_directories(test_campaign PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_campaign DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES LABELS campaign)
set(_cli $<TARGET_FILE:morphplan_cli>)
set(_scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set(_tests)
foreach(_bench table1 frontends figure8 collision)
  add_test(NAME campaign.shard_merge_${_bench} COMMAND bash ${_dir}/shard_merge.sh ${_cli} ${_bench}
    ${_scratch}/shard_merge_${_bench})
  list(APPEND _tests campaign.shard_merge_${_bench})
endforeach()
add_test(NAME campaign.bad_input COMMAND bash ${_dir}/bad_input.sh ${_cli} ${_scratch}/bad_input)
add_test(NAME campaign.gnu_parallel COMMAND bash ${_dir}/gnu_parallel.sh ${_cli} collision ${_scratch}/gnu_parallel)
add_test(NAME campaign.slurm COMMAND bash ${_dir}/slurm_cluster.sh ${_cli} collision ${_scratch}/slurm)
add_test(NAME campaign.ompl_statistics COMMAND bash ${_dir}/ompl_statistics.sh ${_cli} ${_scratch}/ompl_statistics)
list(APPEND _tests campaign.bad_input campaign.gnu_parallel campaign.slurm campaign.ompl_statistics)
set_tests_properties(${_tests} PROPERTIES LABELS campaign TIMEOUT 600)
set_tests_properties(campaign.slurm PROPERTIES SKIP_RETURN_CODE 77)
