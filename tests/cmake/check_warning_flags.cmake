# Issue 14, finding 17: a plain configure (a packager's: no preset) warns but does not make
# warnings errors, every preset that README and CI use does, and GCC 12's -Wrestrict false
# positive at Release's -O3 is no error even then.
#   cmake -DSOURCE=<project> -DSCRATCH=<empty folder> -DGENERATOR=<generator>
#         -P check_warning_flags.cmake

# 1. Every configure preset sets SHADECHECK_WERROR ON, itself or through what it inherits.
file(READ "${SOURCE}/CMakePresets.json" presets)
string(JSON count LENGTH "${presets}" configurePresets)
math(EXPR last "${count} - 1")
function(preset_werror name out)
    foreach(i RANGE ${last})
        string(JSON this GET "${presets}" configurePresets ${i} name)
        if(NOT this STREQUAL name)
            continue()
        endif()
        string(JSON value ERROR_VARIABLE none GET "${presets}" configurePresets ${i}
               cacheVariables SHADECHECK_WERROR)
        if(NOT none)
            set(${out} "${value}" PARENT_SCOPE)
            return()
        endif()
        string(JSON parent ERROR_VARIABLE none GET "${presets}" configurePresets ${i} inherits)
        if(NOT none)
            if(parent MATCHES "^\\[")  # a list: the first one that sets it wins
                string(JSON parent GET "${parent}" 0)
            endif()
            preset_werror("${parent}" value)
            set(${out} "${value}" PARENT_SCOPE)
            return()
        endif()
    endforeach()
    set(${out} "" PARENT_SCOPE)
endfunction()
foreach(i RANGE ${last})
    string(JSON name GET "${presets}" configurePresets ${i} name)
    preset_werror("${name}" werror)
    if(NOT werror STREQUAL "ON")
        message(FATAL_ERROR "configure preset '${name}' does not set SHADECHECK_WERROR ON")
    endif()
endforeach()

# 2. A plain Release configure: the warnings on, -Werror off.
file(REMOVE_RECURSE "${SCRATCH}")
execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${SCRATCH}" -G "${GENERATOR}"
                        -DCMAKE_BUILD_TYPE=Release
                        "-DCMAKE_CXX_COMPILER=${CXX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plain configure failed:\n${log}")
endif()
file(READ "${SCRATCH}/compile_commands.json" commands)
if(NOT commands MATCHES " -Wall " OR NOT commands MATCHES " -Wconversion ")
    message(FATAL_ERROR "a plain configure compiles without the project's warnings")
endif()
if(commands MATCHES "-Werror")
    message(FATAL_ERROR "a plain configure makes warnings errors")
endif()

# 3. With -Werror added (as in the presets) the files GCC 12's -Wrestrict misreads at
#    Release's -O3 still compile (GCC bug 105329): their commands as the plain configure
#    wrote them.
string(JSON entries LENGTH "${commands}")
math(EXPR last "${entries} - 1")
foreach(source reports/atomic_file.cpp apps/shadecheck/progress.cpp)
    set(command "")
    foreach(i RANGE ${last})
        string(JSON file GET "${commands}" ${i} file)
        if(file STREQUAL "${SOURCE}/${source}")
            string(JSON command GET "${commands}" ${i} command)
            string(JSON folder GET "${commands}" ${i} directory)
            break()
        endif()
    endforeach()
    string(REGEX REPLACE " -o [^ ]+" " -o ${SCRATCH}-check.o" command "${command}")
    separate_arguments(command UNIX_COMMAND "${command} -Werror")
    if(NOT command)
        message(FATAL_ERROR "no compile command for ${source}")
    endif()
    execute_process(COMMAND ${command} WORKING_DIRECTORY "${folder}" RESULT_VARIABLE rc
                    OUTPUT_VARIABLE log ERROR_VARIABLE log)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "${source} fails at Release with -Werror:\n${log}")
    endif()
endforeach()
file(REMOVE_RECURSE "${SCRATCH}" "${SCRATCH}-check.o")
message(STATUS "plain configure: warnings without -Werror; presets: -Werror; GCC 12 -Wrestrict not an error")
