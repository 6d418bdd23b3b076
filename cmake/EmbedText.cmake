# embed_text(HEADER INPUTS a.glsl b.css NAMES kA kB): a build step that writes HEADER with
# each text file as an inline constexpr C++ string named after it, written again whenever a
# file changes. The GLSL the OpenGL path compiles (backends/shaders) and the reports' CSS
# (reports/assets) reach the libraries this way; add HEADER to the target's sources.
include_guard(GLOBAL)
function(embed_text header)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "INPUTS;NAMES")
    set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/write_embedded_text.cmake)
    list(JOIN arg_NAMES ", " names)
    get_filename_component(dir ${header} DIRECTORY)
    file(MAKE_DIRECTORY ${dir})
    add_custom_command(
        OUTPUT ${header}
        COMMAND ${CMAKE_COMMAND} "-DINPUTS=${arg_INPUTS}" "-DNAMES=${arg_NAMES}"
                -DOUTPUT=${header} -P ${script}
        DEPENDS ${arg_INPUTS} ${script}
        COMMENT "embed ${names} as text"
        VERBATIM)
endfunction()
