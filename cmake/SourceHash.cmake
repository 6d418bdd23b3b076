# source_hash(HEADER NAME kX BASE DIR INPUTS a.cpp b.h EXTRA text): a build step that writes
# HEADER with the SHA-256 of the input files' names and bytes and of EXTRA as an inline
# constexpr C++ string, written again whenever an input changes. The reference cache
# (apps/shadecheck/reference_cache.h) keys its entries by the reference's sources this way.
include_guard(GLOBAL)
function(source_hash header)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "NAME;BASE;EXTRA" "INPUTS")
    set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/write_source_hash.cmake)
    get_filename_component(dir ${header} DIRECTORY)
    file(MAKE_DIRECTORY ${dir})
    add_custom_command(
        OUTPUT ${header}
        COMMAND ${CMAKE_COMMAND} "-DINPUTS=${arg_INPUTS}" -DNAME=${arg_NAME} -DBASE=${arg_BASE}
                "-DEXTRA=${arg_EXTRA}" -DOUTPUT=${header} -P ${script}
        DEPENDS ${arg_INPUTS} ${script}
        COMMENT "hash the sources of ${arg_NAME}"
        VERBATIM)
endfunction()
