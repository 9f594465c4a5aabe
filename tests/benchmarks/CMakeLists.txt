# Smoke tests of the benchmark programs (built only with MRMP_BUILD_BENCHMARKS).
if(MRMP_BUILD_BENCHMARKS)
  mrmp_add_test(benchmarks_peer_table_test SOURCES peer_table_test.cpp)
  target_compile_definitions(benchmarks_peer_table_test PRIVATE
                             MRMP_PEER_TABLE="$<TARGET_FILE:peer_table>")
  add_dependencies(benchmarks_peer_table_test peer_table)
  mrmp_add_test(benchmarks_study_sample_options_test SOURCES study_sample_options_test.cpp)
  target_compile_definitions(benchmarks_study_sample_options_test PRIVATE
                             MRMP_STUDY_SAMPLE="$<TARGET_FILE:study_sample>")
  add_dependencies(benchmarks_study_sample_options_test study_sample)
endif()
