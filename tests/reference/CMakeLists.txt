add_executable(test_reference
    test_band.cpp
    test_camera.cpp
    test_case_limits.cpp
    test_case_parser.cpp
    test_fragment.cpp
    test_geometry.cpp
    test_geometry_conventions.cpp
    test_interval.cpp
    test_judge.cpp
    test_lighting.cpp
    test_parallel.cpp
    test_perturbation.cpp
    test_pipeline.cpp
    test_precision.cpp
    test_probe_measure.cpp
    test_raster.cpp
    test_raster_setup.cpp
    test_robustness.cpp
    test_shade.cpp
    test_exact_unorm.cpp
    test_image.cpp
    test_heap.cpp
    test_texels.cpp
    test_texture.cpp
    test_texture_filtered_value.cpp
    test_trace.cpp
    test_transform.cpp
    test_vertex_stage.cpp
    test_analytic.cpp
    test_analytic_shapes.cpp
    test_differential.cpp
    test_depth_order.cpp
    test_edges.cpp
)
target_link_libraries(test_reference PRIVATE shadecheck_reference glm::glm GTest::gtest_main)
# Label sanitize: also run in the sanitize preset's build (AddressSanitizer, UBSan).
shadecheck_discover_tests(test_reference LABELS unit sanitize)

# PNG and OpenEXR files, the PNG encoder, and case loading with textures.
find_package(ZLIB REQUIRED)
add_executable(test_image_io test_image_io.cpp test_png_encoder.cpp test_case_loader.cpp)
target_link_libraries(test_image_io PRIVATE shadecheck_image_io ZLIB::ZLIB GTest::gtest_main)
shadecheck_discover_tests(test_image_io LABELS unit)
# The files image_io writes, read by an independent implementation (OpenImageIO), and the
# reverse: a binary of its own, since OpenImageIO slows every process that links it.
add_executable(test_image_io_oiio test_image_io_oiio.cpp)
target_link_libraries(test_image_io_oiio PRIVATE shadecheck_image_io PkgConfig::OIIO
                      GTest::gtest_main)
shadecheck_discover_tests(test_image_io_oiio LABELS unit)
