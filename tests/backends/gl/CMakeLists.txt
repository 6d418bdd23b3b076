# Mesa loads one Gallium driver per process, so every test must run in a process of its own:
# gtest_discover_tests registers each test (each driver instance of a parameterized one) as
# its own ctest entry, run with --gtest_filter in a fresh process.
add_executable(test_gl_backend test_gl_backend.cpp test_gl_texturing.cpp)
target_link_libraries(test_gl_backend PRIVATE shadecheck_gl GTest::gtest_main)
# The labels, and LeakSanitizer's suppressions for OSMesa's own leak (lsan.supp; ignored by
# builds without sanitizers).
shadecheck_discover_tests(test_gl_backend LABELS unit gl
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# The GLSL path on the same three drivers, judged against the suite's own cases.
add_executable(test_gl_glsl test_glsl_path.cpp)
target_link_libraries(test_gl_glsl PRIVATE shadecheck_gl shadecheck_image_io GTest::gtest_main)
target_compile_definitions(test_gl_glsl PRIVATE SHADECHECK_SOURCE_CASES="${PROJECT_SOURCE_DIR}/cases")
shadecheck_discover_tests(test_gl_glsl LABELS unit gl
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# The float target (renderFloat) on the three drivers and both paths.
add_executable(test_gl_float_target test_float_target.cpp)
target_link_libraries(test_gl_float_target PRIVATE shadecheck_gl GTest::gtest_main)
shadecheck_discover_tests(test_gl_float_target LABELS unit gl
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
