# One ctest test per case and backend: `shadecheck run` on that case alone, so that a
# failure names its case, and the test's folder keeps its report. The project's baseline
# (baseline.txt here) names the known failures, and a failing test prints CDash's
# measurement tags, so that CDash shows its driver image, heatmap and mask. The reference
# cache lies in the build folder (not the user's): one test's bands serve the next.
# A regular expression over case ids ("^lighting\\."): only the cases it matches get
# conformance tests. Empty: every case. The sanitize preset takes a subset.
set(SHADECHECK_CONFORMANCE_CASES "" CACHE STRING "Cases (a regex over ids) that get ctest tests")
set(SHADECHECK_BASELINE "${CMAKE_CURRENT_SOURCE_DIR}/baseline.txt" CACHE FILEPATH
    "The known failures, flakes and skips of the conformance tests")

file(GLOB_RECURSE case_files CONFIGURE_DEPENDS RELATIVE "${PROJECT_SOURCE_DIR}/cases"
     "${PROJECT_SOURCE_DIR}/cases/*.toml")
foreach(case_file IN LISTS case_files)
    string(REGEX REPLACE "\\.toml$" "" case_id "${case_file}")
    string(REPLACE "/" "." case_id "${case_id}")
    if(SHADECHECK_CONFORMANCE_CASES AND NOT case_id MATCHES "${SHADECHECK_CONFORMANCE_CASES}")
        continue()
    endif()
    string(REPLACE "." "\\." case_regex "${case_id}")
    foreach(backend IN LISTS SHADECHECK_CONFORMANCE_BACKENDS)
        set(test_name "conformance.${backend}.${case_id}")
        add_test(NAME "${test_name}"
                 COMMAND shadecheck run
                         --cases "${PROJECT_SOURCE_DIR}/cases"
                         --filter "^${case_regex}$"
                         --backends "${backend}"
                         --baseline "${SHADECHECK_BASELINE}"
                         --ctest-measurements
                         --cache "${CMAKE_BINARY_DIR}/reference-cache"
                         --out "${CMAKE_BINARY_DIR}/conformance/${backend}/${case_id}")
        set_tests_properties("${test_name}" PROPERTIES LABELS "conformance;${backend}" TIMEOUT 300)
        if(backend STREQUAL "vk-lavapipe")
            # Only lavapipe's ICD: the others cost instance creation time (platform notes).
            set_tests_properties("${test_name}" PROPERTIES
                ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
        endif()
    endforeach()
endforeach()
