# Mesa loads one Gallium driver per process, so every test must run in a process of its own:
# gtest_discover_tests registers each test (each driver instance of a parameterized one) as
# its own ctest entry, run with --gtest_filter in a fresh process.
include(GoogleTest)

add_executable(test_gl_osmesa test_osmesa.cpp)
target_link_libraries(test_gl_osmesa PRIVATE shadecheck_gl GTest::gtest_main)
gtest_discover_tests(test_gl_osmesa TEST_LIST test_gl_osmesa_TESTS NO_PRETTY_VALUES)

# The labels, and LeakSanitizer's suppressions for OSMesa's own leak (lsan.supp; ignored by
# builds without sanitizers). gtest_discover_tests(PROPERTIES LABELS "unit;gl") flattens the
# list (CMake 3.25 sets LABELS to "unit" and a property named "gl"), so a file that ctest
# reads after the discovered tests sets them instead.
set(properties_file ${CMAKE_CURRENT_BINARY_DIR}/test_gl_osmesa_properties.cmake)
file(WRITE ${properties_file}
     "if(test_gl_osmesa_TESTS)\n"
     "  set_tests_properties(\${test_gl_osmesa_TESTS} PROPERTIES LABELS \"unit;gl\"\n"
     "    ENVIRONMENT \"LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp\")\n"
     "endif()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${properties_file})
