# The report writers: results.json, junit.xml, index.html and the error images.
add_library(shadecheck_reports STATIC
    atomic_file.cpp
    driver_pairs_html.cpp
    error_images.cpp
    html_report.cpp
    junit.cpp
    markup_escape.cpp
    negative_cases.cpp
    number_format.cpp
    probe_report.cpp
    report_layout.cpp
    results_json.cpp
    run_report.cpp
    worst_pixel_box.cpp
)
target_include_directories(shadecheck_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_reports
    PUBLIC shadecheck_backend_info shadecheck_reference
    PRIVATE nlohmann_json::nlohmann_json)
