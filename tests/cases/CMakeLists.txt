# The case catalogue: docs/coverage.md maps every section of the lecture to existing cases.
add_executable(test_cases test_coverage.cpp test_catalogue_texels.cpp)
target_link_libraries(test_cases PRIVATE shadecheck_reference GTest::gtest_main)
target_compile_definitions(test_cases PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_cases LABELS unit)

# The negative cases, judged against the reference's own image (no driver needed). A binary
# of its own: it loads cases with their textures through OpenImageIO (platform-notes.md).
add_executable(test_negative_cases test_negative_cases.cpp)
target_link_libraries(test_negative_cases PRIVATE shadecheck_image_io GTest::gtest_main)
target_compile_definitions(test_negative_cases PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_negative_cases LABELS unit sanitize)

# How much the filtered-value term widens the catalogue's bands (docs/design.md, "The band").
add_executable(test_band_width test_band_width.cpp)
target_link_libraries(test_band_width PRIVATE shadecheck_image_io GTest::gtest_main)
target_compile_definitions(test_band_width PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_band_width LABELS unit)

# docs/coverage.md's state table: every piece of state the suite sets changes the image of
# its case beyond the band (no driver needed). It loads textures too.
add_executable(test_state_coverage test_state_coverage.cpp)
target_link_libraries(test_state_coverage PRIVATE shadecheck_image_io GTest::gtest_main)
target_compile_definitions(test_state_coverage PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_state_coverage LABELS unit)

# renderNominal against the full reference's nominal image, and both against the fragment
# stage as the trace evaluates it, over the whole catalogue.
add_executable(test_nominal_image test_nominal_image.cpp)
target_link_libraries(test_nominal_image PRIVATE shadecheck_image_io GTest::gtest_main)
target_compile_definitions(test_nominal_image PRIVATE SHADECHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
shadecheck_discover_tests(test_nominal_image LABELS unit sanitize)
