# Every C++ source and header of the project as .clang-format at the root formats it: the
# style DESIGN.md asks for, kept by a test rather than by hand. Files are found at test time
# (below the project's code folders, build folders aside), so a new file is checked too.
#   cmake -DSOURCE=<project> -DCLANG_FORMAT=<clang-format> -P check_format.cmake
set(files)
foreach(dir reference backends reports apps tests)
    file(GLOB_RECURSE found LIST_DIRECTORIES false "${SOURCE}/${dir}/*.cpp" "${SOURCE}/${dir}/*.h")
    list(APPEND files ${found})
endforeach()
list(LENGTH files count)
if(count LESS 100)
    message(FATAL_ERROR "only ${count} sources below ${SOURCE}: is SOURCE the project?")
endif()
execute_process(COMMAND "${CLANG_FORMAT}" --dry-run -Werror --style=file ${files}
                WORKING_DIRECTORY "${SOURCE}" RESULT_VARIABLE rc ERROR_VARIABLE errors)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "not as .clang-format formats them (run clang-format -i on them):\n"
                        "${errors}")
endif()
message(STATUS "${count} sources formatted as .clang-format says")
