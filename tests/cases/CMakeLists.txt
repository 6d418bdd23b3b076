# The case catalogue: docs/coverage.md maps every section of the lecture to existing cases.
add_executable(test_cases test_coverage.cpp)
target_link_libraries(test_cases PRIVATE shadecheck_reference GTest::gtest_main)
target_compile_definitions(test_cases PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_cases LABELS unit)
