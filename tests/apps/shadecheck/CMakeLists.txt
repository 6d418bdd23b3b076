add_executable(test_harness test_artefacts.cpp test_run.cpp test_worker.cpp test_baseline.cpp
                            test_provoking_vertex.cpp test_driver_pairs.cpp test_explain.cpp
                            test_compare.cpp test_merge.cpp test_progress.cpp
                            test_worker_profile.cpp)
target_link_libraries(test_harness PRIVATE shadecheck_harness GTest::gtest_main
                                           nlohmann_json::nlohmann_json)
target_compile_definitions(test_harness PRIVATE SHADECHECK_SOURCE_CASES="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(test_harness PROPERTIES LABELS unit)
