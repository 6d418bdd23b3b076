# One bounded libFuzzer run (ctest fuzz.*): a fresh corpus seeded with the files matching
# PATTERN below each folder of SEEDS, SECONDS of fuzzing; fails on a crash, a leak, an input
# over 10 s or over 2 GB. Prints the executions done.
#   cmake -DFUZZER=exe -DDICTIONARY=d -DSECONDS=s "-DSEEDS=dir;dir" -DPATTERN=*.toml
#         -DWORK=scratch -P run_fuzzer.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
set(count 0)
foreach(dir IN LISTS SEEDS)
    file(GLOB_RECURSE files ${dir}/${PATTERN})
    foreach(file IN LISTS files)
        math(EXPR count "${count} + 1")
        get_filename_component(name ${file} NAME)
        file(COPY_FILE ${file} ${WORK}/corpus/${count}-${name})
    endforeach()
endforeach()
message(STATUS "${count} seeds")
execute_process(
    COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048
            -detect_leaks=1 -print_final_stats=1 -dict=${DICTIONARY}
            -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE out)
string(REGEX MATCH "stat::number_of_executed_units: *[0-9]+" executed "${out}")
file(GLOB artifacts ${WORK}/artifacts/*)
if(NOT result EQUAL 0 OR artifacts)
    message(FATAL_ERROR "${out}\n${FUZZER} failed (${result}); the input is kept as: "
                        "${artifacts}\n(reproduce: ${FUZZER} FILE)")
endif()
message(STATUS "${executed} in ${SECONDS} s, no crash, leak, timeout or out-of-memory")
