include(GoogleTest)

# gtest_discover_tests for a test binary whose tests carry several labels (and, optionally,
# environment entries). gtest_discover_tests(PROPERTIES LABELS "unit;gl") flattens the list
# in CMake 3.25 (LABELS becomes "unit" and a property named "gl" appears), so a file that
# ctest reads after discovering the tests sets the properties instead.
function(shadecheck_discover_tests target)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LABELS;ENVIRONMENT")
    # A loaded machine can take more than the default 5 s to list the tests of a binary.
    gtest_discover_tests(${target} TEST_LIST ${target}_TESTS NO_PRETTY_VALUES
                         DISCOVERY_TIMEOUT 60)
    set(properties "LABELS \"${arg_LABELS}\"")
    if(arg_ENVIRONMENT)
        string(APPEND properties " ENVIRONMENT \"${arg_ENVIRONMENT}\"")
    endif()
    set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_properties.cmake)
    file(WRITE ${file}
         "if(${target}_TESTS)\n"
         "  set_tests_properties(\${${target}_TESTS} PROPERTIES ${properties})\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()

# The drivers under test: each gets a conformance test per case (conformance/), and the
# stress test runs on them (apps/shadecheck/).
set(SHADECHECK_CONFORMANCE_BACKENDS "gl-llvmpipe;gl-softpipe;gl-zink;vk-lavapipe" CACHE STRING
    "Backends that get a ctest test per case")
# A build folder configured before vk-lavapipe joined still holds the old default in its
# cache; that default (not a choice someone made) becomes the new one.
if(SHADECHECK_CONFORMANCE_BACKENDS STREQUAL "gl-llvmpipe;gl-softpipe;gl-zink")
    set_property(CACHE SHADECHECK_CONFORMANCE_BACKENDS PROPERTY VALUE
                 "gl-llvmpipe;gl-softpipe;gl-zink;vk-lavapipe")
endif()

add_subdirectory(reference)
add_subdirectory(cases)
add_subdirectory(backends)
add_subdirectory(backends/gl)
add_subdirectory(backends/vulkan)
add_subdirectory(reports)
add_subdirectory(apps/shadecheck)
add_subdirectory(apps/microbench)
add_subdirectory(conformance)
add_subdirectory(cmake)
option(SHADECHECK_FUZZ "Build the libFuzzer targets (Clang only; tests/fuzz)" OFF)
if(SHADECHECK_FUZZ)
    add_subdirectory(fuzz)
endif()
