add_executable(test_harness test_run.cpp)
target_link_libraries(test_harness PRIVATE shadecheck_harness GTest::gtest_main)
gtest_discover_tests(test_harness PROPERTIES LABELS unit)
