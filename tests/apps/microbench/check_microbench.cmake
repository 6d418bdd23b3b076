# cmake -DMICROBENCH=exe -P check_microbench.cmake: runs every benchmark with a tiny minimum
# time and checks that it exits 0 and that each expected benchmark reported a result with
# its items per second. The names are listed here, not taken from the program.
set(expected
    lightVertexDouble lightVertexInterval
    phongFragmentNominal phongFragmentBand
    bilinearSample bilinearSampleBand
    triangleSetup/128 triangleSetup/1
    judgeImage/0 judgeImage/1
    torusNominal/256/real_time torusNominal/1024/real_time
    torusBand/256/real_time torusBand/1024/real_time
    targetTorusNominal/1024/real_time targetTorusBand/1024/real_time)
execute_process(COMMAND "${MICROBENCH}" --benchmark_min_time=0.001 --benchmark_format=console
                RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE errors)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "shadecheck_microbench exited ${rc}:\n${output}\n${errors}")
endif()
foreach(name IN LISTS expected)
    string(REPLACE "/" "\\/" pattern "${name}")
    if(NOT output MATCHES "\n${pattern} +[^\n]*items_per_second=")
        message(FATAL_ERROR "no result with items per second for ${name}:\n${output}")
    endif()
endforeach()
