# The report writers: results.json, junit.xml, the pages (a run's index.html, compare's
# index.html and compare.json, probe.html and probe.json) and the error images. Every page
# takes its style from assets/report.css, embedded as text at build time (embed_text,
# cmake/EmbedText.cmake: the mechanism that embeds the GLSL).
set(report_css_header ${CMAKE_CURRENT_BINARY_DIR}/generated/report_css.h)
include(${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
embed_text(${report_css_header} INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/assets/report.css
           NAMES kReportCss)

add_library(shadecheck_reports STATIC
    atomic_file.cpp
    bench_page.cpp
    compare_report.cpp
    csv_table.cpp
    driver_pairs_html.cpp
    error_images.cpp
    html_page.cpp
    html_report.cpp
    junit.cpp
    markup_escape.cpp
    negative_cases.cpp
    number_format.cpp
    probe_report.cpp
    report_files.cpp
    report_layout.cpp
    results_json.cpp
    run_report.cpp
    svg_plot.cpp
    worst_pixel_box.cpp
    ${report_css_header}
)
target_include_directories(shadecheck_reports PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadecheck_reports
    PUBLIC shadecheck_backend_info shadecheck_reference
    PRIVATE nlohmann_json::nlohmann_json)
