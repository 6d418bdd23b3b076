# The Vulkan backend (vk-lavapipe, vk-<device>): GLSL 450 shaders compiled by glslc at build
# time and embedded in the library as arrays (embed_spirv.cmake).
find_package(Vulkan REQUIRED COMPONENTS glslc)

# shaders/fixed.{vert,frag} are Vulkan's prologue around the GLSL it shares with the OpenGL
# path (backends/shaders).
set(shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(shared_shader_dir ${CMAKE_CURRENT_SOURCE_DIR}/../shaders)
set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${generated_dir})
set(generated_headers "")
foreach(stage vert frag)
    set(source ${shader_dir}/fixed.${stage})
    set(spv ${generated_dir}/fixed_${stage}.spv)
    set(header ${generated_dir}/fixed_${stage}_spv.h)
    add_custom_command(
        OUTPUT ${header}
        COMMAND Vulkan::glslc --target-env=vulkan1.1 -Werror -I ${shader_dir} -I ${shared_shader_dir}
                -o ${spv} ${source}
        COMMAND ${CMAKE_COMMAND} -DINPUT=${spv} -DOUTPUT=${header} -DNAME=kFixed_${stage}_spv
                -P ${shared_shader_dir}/embed_spirv.cmake
        DEPENDS ${source} ${shader_dir}/vulkan_prologue.glsl ${shared_shader_dir}/scene.glsl
                ${shared_shader_dir}/fixed_vertex.glsl ${shared_shader_dir}/fixed_fragment.glsl
                ${shared_shader_dir}/embed_spirv.cmake
        COMMENT "glslc fixed.${stage}"
        VERBATIM)
    list(APPEND generated_headers ${header})
endforeach()

add_library(shadecheck_vulkan STATIC
    vulkan_context.cpp
    vulkan_pipeline.cpp
    vulkan_resources.cpp
    vulkan_target.cpp
    vulkan_device.cpp
    vulkan_textures.cpp
    vulkan_frame.cpp
    vulkan_backend.cpp
    ${generated_headers})
target_include_directories(shadecheck_vulkan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${generated_dir})
target_link_libraries(shadecheck_vulkan PUBLIC shadecheck_reference shadecheck_drawability Vulkan::Vulkan
                      PRIVATE shadecheck_shaders)
