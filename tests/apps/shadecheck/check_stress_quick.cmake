# `shadecheck stress --seed 1 --count 24 --backends BACKENDS --jobs 2`: exit 0 (the harness worked
# and the reference stayed finite, whatever the drivers did), the scenes written beside the
# run folder, and every scene named in results.json and index.html.
# cmake -DSHADECHECK=exe -DBACKENDS=a,b -DSCRATCH=dir -P check_stress_quick.cmake
set(count 24)
file(REMOVE_RECURSE "${SCRATCH}" "${SCRATCH}.cases")
execute_process(
    COMMAND "${SHADECHECK}" stress --seed 1 --count ${count} --backends "${BACKENDS}" --jobs 2
            --out "${SCRATCH}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shadecheck stress exited ${rc}:\n${output}")
endif()
if(NOT output MATCHES "stress: ${count} scenes\n")
    message(FATAL_ERROR "no summary of ${count} scenes:\n${output}")
endif()
file(GLOB scenes RELATIVE "${SCRATCH}.cases" "${SCRATCH}.cases/*.toml")
list(LENGTH scenes n)
if(NOT n EQUAL count)
    message(FATAL_ERROR "${SCRATCH}.cases holds ${n} scenes, not ${count}")
endif()
file(READ "${SCRATCH}/results.json" results)
file(READ "${SCRATCH}/index.html" html)
string(JSON rows LENGTH "${results}" results)
foreach(scene IN LISTS scenes)
    string(REGEX REPLACE "\\.toml$" "" id "${scene}")
    if(NOT results MATCHES "\"case\": *\"${id}\"")
        message(FATAL_ERROR "results.json has no row of ${id}")
    endif()
    string(FIND "${html}" "${id}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "index.html does not name ${id}")
    endif()
endforeach()
message(STATUS "${count} scenes, ${rows} rows")
