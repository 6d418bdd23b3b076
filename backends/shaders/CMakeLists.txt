# What the Vulkan and the OpenGL GLSL paths share: the GLSL of fixed-function GL's pipeline
# (scene.glsl, fixed_vertex.glsl, fixed_fragment.glsl; each API adds a prologue of macros)
# and the std140 uniform block they read (scene_block.*). The GL path compiles the sources at
# run time from the text embed_text.cmake writes into generated/glsl_sources.h; the Vulkan
# build compiles them with glslc (backends/vulkan).
set(shader_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/scene.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/fixed_vertex.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/fixed_fragment.glsl)
set(shader_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${shader_generated_dir})
set(glsl_header ${shader_generated_dir}/glsl_sources.h)
add_custom_command(
    OUTPUT ${glsl_header}
    COMMAND ${CMAKE_COMMAND} "-DINPUTS=${shader_sources}"
            "-DNAMES=kSceneGlsl;kFixedVertexGlsl;kFixedFragmentGlsl" -DOUTPUT=${glsl_header}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${shader_sources} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "embed the shared GLSL as text"
    VERBATIM)

add_library(shadecheck_shaders STATIC scene_block.cpp ${glsl_header})
target_include_directories(shadecheck_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${shader_generated_dir})
target_link_libraries(shadecheck_shaders PUBLIC shadecheck_reference)
