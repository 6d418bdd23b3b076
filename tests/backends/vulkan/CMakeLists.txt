# The Vulkan backend's unit tests, each in its own process (gtest_discover_tests), and one
# run of every case on vk-lavapipe under the Khronos validation layer that fails on any
# validation message (the backend turns each into a render error, which the run prints).
add_executable(test_vulkan test_vulkan.cpp)
target_link_libraries(test_vulkan PRIVATE shadecheck_vulkan GTest::gtest_main)
shadecheck_discover_tests(test_vulkan LABELS unit vulkan)

# Every case under the validation layer. The run's own verdicts (a case outside its band)
# are the conformance tests' business: this test passes when the run finishes and fails on
# any validation message, crash or timeout. Without Vulkan the backend is skipped and the
# test passes. The reference cache lies in the build folder, as the conformance tests' does.
add_test(NAME vulkan.validation
         COMMAND shadecheck run --cases ${PROJECT_SOURCE_DIR}/cases --backends vk-lavapipe
                 --cache ${CMAKE_BINARY_DIR}/reference-cache
                 --out ${CMAKE_BINARY_DIR}/vulkan-validation)
set_tests_properties(vulkan.validation PROPERTIES
    LABELS "vulkan;validation"
    ENVIRONMENT "SHADECHECK_VULKAN_VALIDATION=1;VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
    PASS_REGULAR_EXPRESSION "results: "
    FAIL_REGULAR_EXPRESSION "validation (error|warning)|validation message|crash |timeout "
    TIMEOUT 300)
