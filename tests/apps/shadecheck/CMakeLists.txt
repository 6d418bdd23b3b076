add_executable(test_harness test_artefacts.cpp test_coverage_regions.cpp test_run.cpp test_worker.cpp test_baseline.cpp
                            test_provoking_vertex.cpp test_driver_pairs.cpp test_explain.cpp
                            test_compare.cpp test_merge.cpp test_progress.cpp
                            test_worker_profile.cpp test_probe.cpp test_plan.cpp
                            test_image_store.cpp test_row_images.cpp test_run_textures.cpp
                            test_terminal_text.cpp test_output_folder.cpp test_backend_list.cpp
                            test_faults.cpp test_staged_folder.cpp
                            test_cache_entry.cpp test_reference_cache.cpp test_run_cache.cpp)
target_link_libraries(test_harness PRIVATE shadecheck_harness GTest::gtest_main
                                           nlohmann_json::nlohmann_json)
target_compile_definitions(test_harness PRIVATE SHADECHECK_SOURCE_CASES="${PROJECT_SOURCE_DIR}/cases")
gtest_discover_tests(test_harness DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The stress scenes (parse only, and the reference on 24 of them) and the stress summary.
add_executable(test_stress test_stress_scenes.cpp test_stress_summary.cpp)
target_link_libraries(test_stress PRIVATE shadecheck_harness GTest::gtest_main)
gtest_discover_tests(test_stress DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# `shadecheck stress` end to end on the drivers under test (label stress): exit 0, and
# results.json and index.html name every scene.
string(REPLACE ";" "," stress_backends "${SHADECHECK_CONFORMANCE_BACKENDS}")
add_test(NAME stress.quick
         COMMAND ${CMAKE_COMMAND} -DSHADECHECK=$<TARGET_FILE:shadecheck>
                 -DBACKENDS=${stress_backends}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/stress-quick
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stress_quick.cmake)
set_tests_properties(stress.quick PROPERTIES LABELS stress TIMEOUT 180)

# --filter and baseline patterns on input a backtracking matcher takes minutes on: the
# TIMEOUT is what fails the test if matching is not linear.
add_executable(test_patterns test_patterns.cpp)
target_link_libraries(test_patterns PRIVATE shadecheck_harness GTest::gtest_main)
gtest_discover_tests(test_patterns DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 30)

# The probes on each driver: one ctest entry per backend, labelled probe, the backend's name
# and its API; a backend that cannot start here prints gtest's SKIPPED, which ctest reports
# as skipped.
add_executable(test_probe_drivers test_probe_drivers.cpp)
target_link_libraries(test_probe_drivers PRIVATE shadecheck_harness GTest::gtest_main)
foreach(backend IN ITEMS gl-llvmpipe gl-softpipe gl-zink vk-lavapipe)
    if(backend MATCHES "^vk-")
        set(api vulkan)
        # Only lavapipe's ICD: the others cost instance creation time (platform notes).
        set(environment "SHADECHECK_PROBE_BACKEND=${backend};VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
    else()
        set(api gl)
        set(environment "SHADECHECK_PROBE_BACKEND=${backend}")
    endif()
    add_test(NAME probe.${backend} COMMAND test_probe_drivers)
    set_tests_properties(probe.${backend} PROPERTIES
        LABELS "probe;${backend};${api}" ENVIRONMENT "${environment}" TIMEOUT 300
        SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()

# `shadecheck render --path`: the path chosen draws the case (Phong shading needs GLSL),
# fixed function vetoes it with its reason, and a path the backend lacks is bad input.
set(phong_case "${PROJECT_SOURCE_DIR}/cases/lighting/variant_classic_phong_specular.toml")
add_test(NAME cli.render_path_glsl
         COMMAND shadecheck render --case "${phong_case}" --backend gl-llvmpipe --path glsl
                 --out "${CMAKE_CURRENT_BINARY_DIR}/render-path-glsl.png")
add_test(NAME cli.render_path_fixed_function_vetoes
         COMMAND shadecheck render --case "${phong_case}" --backend gl-llvmpipe
                 --path fixed-function --out "${CMAKE_CURRENT_BINARY_DIR}/render-path-ff.png")
set_tests_properties(cli.render_path_fixed_function_vetoes PROPERTIES
    PASS_REGULAR_EXPRESSION "gl-llvmpipe cannot render .* on fixed-function: ")
add_test(NAME cli.render_path_unknown
         COMMAND shadecheck render --case "${phong_case}" --backend gl-llvmpipe --path nope
                 --out "${CMAKE_CURRENT_BINARY_DIR}/render-path-nope.png")
set_tests_properties(cli.render_path_unknown PROPERTIES
    PASS_REGULAR_EXPRESSION "--path nope: gl-llvmpipe draws on fixed-function, glsl")
set_tests_properties(cli.render_path_glsl cli.render_path_fixed_function_vetoes
                     cli.render_path_unknown PROPERTIES LABELS "unit;gl")

# `--backends` naming a backend twice, also through `all`, is bad usage before anything runs
# (issue 14, finding 14); the message names it.
add_test(NAME cli.backends_named_twice
         COMMAND shadecheck run --backends all,gl-llvmpipe
                 --out "${CMAKE_CURRENT_BINARY_DIR}/backends-named-twice")
set_tests_properties(cli.backends_named_twice PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "--backends names gl-llvmpipe twice \\(by 'all' and 'gl-llvmpipe'\\)")

# A timeout is a finite number of seconds up to a day (issue 14, finding 13): nan and 1e10
# are bad usage before anything runs, with the allowed range named.
foreach(bad nan 1e10 0 -1 inf)
    add_test(NAME cli.timeout_${bad}
             COMMAND shadecheck run --timeout ${bad} --out "${CMAKE_CURRENT_BINARY_DIR}/timeout-${bad}")
    set_tests_properties(cli.timeout_${bad} PROPERTIES LABELS unit
        PASS_REGULAR_EXPRESSION "a timeout is a number of seconds in \\(0, 86400\\], not ${bad}")
endforeach()

# `shadecheck run` killed at seeded random moments and stopped by a full disk: the run folder
# is whole or untouched (issue 14, findings 6, 7). Runs the binary itself.
add_executable(test_run_kill test_run_kill.cpp)
target_link_libraries(test_run_kill PRIVATE shadecheck_harness GTest::gtest_main
                                            nlohmann_json::nlohmann_json)
target_compile_definitions(test_run_kill PRIVATE SHADECHECK_BINARY="$<TARGET_FILE:shadecheck>")
add_dependencies(test_run_kill shadecheck)
gtest_discover_tests(test_run_kill DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit TIMEOUT 120)

# The reference cache's options on the command line: the default folder, --cache, --no-cache.
add_test(NAME cli.run_cache_options
         COMMAND "${CMAKE_COMMAND}" -DSHADECHECK=$<TARGET_FILE:shadecheck>
                 -DCASES=${PROJECT_SOURCE_DIR}/cases
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/cache-options
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_cache_options.cmake)
set_tests_properties(cli.run_cache_options PROPERTIES LABELS unit TIMEOUT 120)

# bench's arithmetic, and `shadecheck bench --quick` checked for consistency (never a time).
add_executable(test_bench_stats test_bench_stats.cpp)
target_link_libraries(test_bench_stats PRIVATE shadecheck_harness GTest::gtest_main)
gtest_discover_tests(test_bench_stats DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
add_executable(test_bench_quick test_bench_quick.cpp)
target_link_libraries(test_bench_quick PRIVATE shadecheck_harness GTest::gtest_main)
target_compile_definitions(test_bench_quick PRIVATE
    SHADECHECK_BINARY="$<TARGET_FILE:shadecheck>")
add_dependencies(test_bench_quick shadecheck)
add_test(NAME bench.quick COMMAND test_bench_quick)
set_tests_properties(bench.quick PROPERTIES LABELS bench TIMEOUT 120
    ENVIRONMENT "VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
