# What the Vulkan and the OpenGL GLSL paths share: the GLSL of fixed-function GL's pipeline
# (scene.glsl, fixed_vertex.glsl, fixed_fragment.glsl; each API adds a prologue of macros)
# and the std140 uniform block they read (scene_block.*). The GL path compiles the sources at
# run time from the text embed_text (cmake/EmbedText.cmake) writes into
# generated/glsl_sources.h; the Vulkan build compiles them with glslc (backends/vulkan).
set(shader_sources
    ${CMAKE_CURRENT_SOURCE_DIR}/scene.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/fixed_vertex.glsl
    ${CMAKE_CURRENT_SOURCE_DIR}/fixed_fragment.glsl)
set(shader_generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(glsl_header ${shader_generated_dir}/glsl_sources.h)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
embed_text(${glsl_header} INPUTS ${shader_sources}
           NAMES kSceneGlsl kFixedVertexGlsl kFixedFragmentGlsl)

add_library(shadecheck_shaders STATIC scene_block.cpp ${glsl_header})
target_include_directories(shadecheck_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${shader_generated_dir})
target_link_libraries(shadecheck_shaders PUBLIC shadecheck_reference)
