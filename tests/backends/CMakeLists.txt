# BackendInfo's codec: no GPU, no backend started.
add_executable(test_backend_info test_backend_info_json.cpp)
target_link_libraries(test_backend_info PRIVATE shadecheck_backend_info GTest::gtest_main)
gtest_discover_tests(test_backend_info PROPERTIES LABELS unit)
