add_subdirectory(shaders)
add_subdirectory(gl)
add_subdirectory(vulkan)

add_library(shadecheck_backends STATIC
    backend_registry.cpp
    analytic_backend.cpp
    reference_backend.cpp
)
target_include_directories(shadecheck_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_backends PUBLIC shadecheck_reference PRIVATE shadecheck_gl shadecheck_vulkan)
target_compile_definitions(shadecheck_backends PRIVATE SHADECHECK_VERSION="${SHADECHECK_VERSION}")
