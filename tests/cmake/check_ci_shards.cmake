# docs/ci.md's sharded run, locally: scripts/ci-shard.sh runs 3 shards of a few cases and
# merges them, as each CI job would; the merged run must equal one full run of the same cases
# (shadecheck compare: no change of any row), and a bad shard number must fail its job.
# cmake -DSOURCE=dir -DSHADECHECK=exe -DSCRATCH=dir -P check_ci_shards.cmake
file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(filter "^lighting\\.(attenuation|spot_cutoff_1)")
set(options --cases "${SOURCE}/cases" --filter "${filter}" --backends reference,gl-llvmpipe
            --jobs 2 --no-cache)
function(shard_script)
    execute_process(
        COMMAND "${CMAKE_COMMAND}" -E env "SHADECHECK=${SHADECHECK}"
                bash "${SOURCE}/scripts/ci-shard.sh" ${ARGN}
        RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
    set(rc ${rc} PARENT_SCOPE)
    set(output "${output}" PARENT_SCOPE)
endfunction()

foreach(k 1 2 3)
    shard_script(run ${k} 3 "${SCRATCH}/shard-${k}" ${options})
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "shard ${k} of 3 exited ${rc}:\n${output}")
    endif()
endforeach()
shard_script(merge "${SCRATCH}/merged" "${SCRATCH}/shard-1" "${SCRATCH}/shard-2"
             "${SCRATCH}/shard-3")
if(rc GREATER 1)
    message(FATAL_ERROR "the merge exited ${rc}:\n${output}")
endif()

execute_process(
    COMMAND "${SHADECHECK}" run ${options} --baseline "${SOURCE}/tests/conformance/baseline.txt"
            --out "${SCRATCH}/full"
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(rc GREATER 1)
    message(FATAL_ERROR "the full run exited ${rc}:\n${output}")
endif()
execute_process(
    COMMAND "${SHADECHECK}" compare "${SCRATCH}/full" "${SCRATCH}/merged" --out "${SCRATCH}/compare"
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 0 OR NOT output MATCHES
       "compare: 0 regressions, 0 fixes, 0 other changes, 0 new, 0 removed, ([0-9]+) unchanged")
    message(FATAL_ERROR "the merged shards differ from the full run (exit ${rc}):\n${output}")
endif()
if(CMAKE_MATCH_1 LESS 10)
    message(FATAL_ERROR "only ${CMAKE_MATCH_1} rows compared:\n${output}")
endif()

# A shard number outside 1..N is bad usage: the job fails.
shard_script(run 4 3 "${SCRATCH}/shard-4" ${options})
if(NOT rc EQUAL 2)
    message(FATAL_ERROR "shard 4 of 3 exited ${rc}, not 2:\n${output}")
endif()
