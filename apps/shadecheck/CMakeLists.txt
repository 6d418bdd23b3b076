# The command-line program and the harness behind `run`.
add_library(shadecheck_harness STATIC
    artefacts.cpp
    backend_list.cpp
    bench.cpp
    bench_costs.cpp
    bench_driver.cpp
    bench_scenes.cpp
    bench_stages.cpp
    bench_stats.cpp
    bench_studies.cpp
    baseline.cpp
    case_run.cpp
    compare.cpp
    coverage_regions.cpp
    driver_pairs.cpp
    explain.cpp
    image_store.cpp
    merge.cpp
    output_folder.cpp
    plan.cpp
    probe.cpp
    progress.cpp
    row_images.cpp
    run.cpp
    terminal_text.cpp
    variant.cpp
    worker.cpp
)
target_include_directories(shadecheck_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shadecheck_harness
    PUBLIC shadecheck_backends shadecheck_reports shadecheck_image_io
    PRIVATE nlohmann_json::nlohmann_json PkgConfig::RE2)
target_compile_definitions(shadecheck_harness PRIVATE SHADECHECK_VERSION="${SHADECHECK_VERSION}")

add_executable(shadecheck main.cpp)
target_link_libraries(shadecheck PRIVATE shadecheck_harness CLI11::CLI11)
target_compile_definitions(shadecheck PRIVATE
    SHADECHECK_VERSION="${SHADECHECK_VERSION}"
    SHADECHECK_SOURCE_CASES="${PROJECT_SOURCE_DIR}/cases")
