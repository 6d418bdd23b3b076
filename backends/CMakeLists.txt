# The one drawability check of every driver backend, parameterized by its limits.
add_library(shadecheck_drawability STATIC drawability.cpp)
target_include_directories(shadecheck_drawability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_drawability PUBLIC shadecheck_reference)

add_subdirectory(shaders)
add_subdirectory(gl)
add_subdirectory(vulkan)

# BackendInfo and its JSON codec: nothing GPU, so that the report writers can read it.
add_library(shadecheck_backend_info STATIC backend_info_json.cpp)
target_include_directories(shadecheck_backend_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_backend_info
    PUBLIC shadecheck_reference nlohmann_json::nlohmann_json)

add_library(shadecheck_backends STATIC
    backend_registry.cpp
    analytic_backend.cpp
    reference_backend.cpp
)
target_include_directories(shadecheck_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_backends PUBLIC shadecheck_backend_info shadecheck_reference PRIVATE shadecheck_gl shadecheck_vulkan)
target_compile_definitions(shadecheck_backends PRIVATE SHADECHECK_VERSION="${SHADECHECK_VERSION}")
