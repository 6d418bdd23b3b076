# The exact pipeline: no GPU API in here.
add_library(shadecheck_reference STATIC
    band.cpp
    camera.cpp
    case.cpp
    analytic.cpp
    analytic_shapes.cpp
    case_limits.cpp
    case_parser.cpp
    geometry.cpp
    heap.cpp
    judge.cpp
    perturbation.cpp
    pipeline.cpp
    precision.cpp
    probe_measure.cpp
    probes.cpp
    raster.cpp
    raster_setup.cpp
    shade.cpp
    fragment.cpp
    vertex_stage.cpp
    exact_unorm.cpp
    texels.cpp
    texture.cpp
    trace.cpp
    trace_text.cpp
)
target_include_directories(shadecheck_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(shadecheck_reference PUBLIC PkgConfig::TOMLPP Threads::Threads glm::glm)

add_library(shadecheck_image_io STATIC image_io.cpp png_encoder.cpp case_loader.cpp)
target_link_libraries(shadecheck_image_io PUBLIC shadecheck_reference
                      PRIVATE PNG::PNG PkgConfig::DEFLATE OpenEXR::OpenEXR)
