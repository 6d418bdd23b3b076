include(GoogleTest)

add_subdirectory(reference)
add_subdirectory(backends/gl)
add_subdirectory(backends/vulkan)
add_subdirectory(reports)
add_subdirectory(apps/shadecheck)
add_subdirectory(conformance)
