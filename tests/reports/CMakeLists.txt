include(GoogleTest)

add_executable(test_reports
    sample_report.cpp
    test_atomic_file.cpp
    test_compare_report.cpp
    test_csv_table.cpp
    test_error_images.cpp
    test_html_page.cpp
    test_html_report.cpp
    test_junit.cpp
    test_markup_escape.cpp
    test_negative_cases.cpp
    test_probe_report.cpp
    test_report_files.cpp
    test_results_json.cpp
    test_run_report.cpp
    test_svg_plot.cpp
    test_worst_pixel_box.cpp
)
target_link_libraries(test_reports PRIVATE
    shadecheck_reports nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_reports PRIVATE
    SHADECHECK_REPORT_CSS="${PROJECT_SOURCE_DIR}/reports/assets/report.css")
gtest_discover_tests(test_reports DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# The report in headless Chromium, from a real run (llvmpipe and a deliberately wrong
# driver); skipped with the reason where chromium is not installed.
add_executable(test_browser_report test_browser_report.cpp)
target_link_libraries(test_browser_report PRIVATE
    shadecheck_harness nlohmann_json::nlohmann_json GTest::gtest_main)
shadecheck_discover_tests(test_browser_report LABELS unit gl browser)
