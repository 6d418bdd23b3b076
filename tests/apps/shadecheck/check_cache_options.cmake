# `shadecheck run`'s cache options as the command line takes them: by default the cache lies
# in $XDG_CACHE_HOME/shadecheck, --cache DIR puts it in DIR, and --no-cache stores nothing.
# cmake -DSHADECHECK=exe -DCASES=dir -DSCRATCH=dir -P check_cache_options.cmake
file(REMOVE_RECURSE "${SCRATCH}")
function(run_case out)
    execute_process(
        COMMAND "${CMAKE_COMMAND}" -E env "XDG_CACHE_HOME=${SCRATCH}/xdg" "HOME=${SCRATCH}/home"
                "${SHADECHECK}" run --cases "${CASES}" --filter "^state\\.env_replace$"
                --backends reference --out "${SCRATCH}/${out}" ${ARGN}
        RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "shadecheck run ${ARGN} exited ${rc}:\n${output}")
    endif()
    set(output "${output}" PARENT_SCOPE)
endfunction()
function(count_entries out folder)
    file(GLOB_RECURSE entries "${folder}/*.entry")
    list(LENGTH entries n)
    set(${out} ${n} PARENT_SCOPE)
endfunction()

run_case(no-cache --no-cache)
if(EXISTS "${SCRATCH}/xdg" OR EXISTS "${SCRATCH}/home")
    message(FATAL_ERROR "--no-cache wrote below ${SCRATCH}")
endif()
if(output MATCHES "reference cache")
    message(FATAL_ERROR "--no-cache printed a cache line:\n${output}")
endif()

run_case(default)
count_entries(n "${SCRATCH}/xdg/shadecheck")
if(n EQUAL 0 OR NOT output MATCHES "reference cache ${SCRATCH}/xdg/shadecheck: 0 hits, ${n} misses")
    message(FATAL_ERROR "the default cache holds ${n} entries; the run said:\n${output}")
endif()
run_case(default-again)
if(NOT output MATCHES ": ${n} hits, 0 misses")
    message(FATAL_ERROR "the second run was not served from the cache:\n${output}")
endif()

# The cache beside the run folder, not in it: a run replaces its folder whole when done.
run_case(explicit --cache "${SCRATCH}/explicit-cache")
count_entries(m "${SCRATCH}/explicit-cache")
if(NOT m EQUAL n)
    message(FATAL_ERROR "--cache DIR holds ${m} entries, not ${n}")
endif()

# A cache inside the run folder would go with the old run: the run refuses it, writing nothing.
execute_process(
    COMMAND "${SHADECHECK}" run --cases "${CASES}" --filter "^state\\.env_replace$"
            --backends reference --out "${SCRATCH}/holds-cache" --cache "${SCRATCH}/holds-cache/c"
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 2 OR NOT output MATCHES "overlap: a run replaces its folder whole"
   OR EXISTS "${SCRATCH}/holds-cache")
    message(FATAL_ERROR "a cache inside --out was not refused (exit ${rc}):\n${output}")
endif()
