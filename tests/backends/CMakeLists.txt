# BackendInfo's codec: no GPU, no backend started.
add_executable(test_backend_info test_backend_info_json.cpp)
target_link_libraries(test_backend_info PRIVATE shadecheck_backend_info GTest::gtest_main)
gtest_discover_tests(test_backend_info DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The one drawability check of the driver backends: no GPU, no backend started.
add_executable(test_drawability test_drawability.cpp)
target_link_libraries(test_drawability PRIVATE shadecheck_drawability GTest::gtest_main)
gtest_discover_tests(test_drawability DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
