# Issue 14, finding 17: a plain configure (a packager's: no preset) warns but does not make
# warnings errors, every preset that README and CI use does, and the file GCC 12's
# -Wrestrict misread builds warning-free at Release's -O3.
#   cmake -DSOURCE=<project> -DSCRATCH=<empty folder> -DGENERATOR=<generator>
#         -DCXX=<compiler> -P check_warning_flags.cmake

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
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_COMPILER=${CXX}"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plain configure failed:\n${log}")
endif()
file(READ "${SCRATCH}/compile_commands.json" commands)
file(REMOVE_RECURSE "${SCRATCH}")
if(NOT commands MATCHES " -Wall " OR NOT commands MATCHES " -Wconversion ")
    message(FATAL_ERROR "a plain configure compiles without the project's warnings")
endif()
if(commands MATCHES "-Werror")
    message(FATAL_ERROR "a plain configure makes warnings errors")
endif()

# 3. atomic_file.cpp at Release's optimisation with -Werror (GCC 12 bug 105329).
execute_process(COMMAND "${CXX}" -std=c++20 -O3 -DNDEBUG -Wall -Wextra -Wpedantic -Wshadow
                        -Wconversion -Wno-sign-conversion -Werror -I "${SOURCE}/reference"
                        -I "${SOURCE}/reports" -c "${SOURCE}/reports/atomic_file.cpp" -o
                        "${SCRATCH}-atomic_file.o"
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
file(REMOVE "${SCRATCH}-atomic_file.o")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "reports/atomic_file.cpp warns at -O3:\n${log}")
endif()
message(STATUS "plain configure: warnings without -Werror; presets: -Werror; atomic_file.cpp: clean at -O3")
