# The command-line program and the harness behind `run`.

# The reference's version, for the reference cache (reference_cache.h): the hash of the
# reference's sources, of the variants' code that changes a case before the reference draws
# it, of the coverage regions' code (cached too), and of the compiler and its flags, computed
# again whenever one of them changes.
include(${PROJECT_SOURCE_DIR}/cmake/SourceHash.cmake)
file(GLOB reference_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reference/*.cpp
     ${PROJECT_SOURCE_DIR}/reference/*.h)
set(reference_version_header ${CMAKE_CURRENT_BINARY_DIR}/generated/reference_version.h)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
source_hash(${reference_version_header} NAME kReferenceVersion BASE ${PROJECT_SOURCE_DIR}
    INPUTS ${reference_sources} ${CMAKE_CURRENT_SOURCE_DIR}/variant.cpp
           ${CMAKE_CURRENT_SOURCE_DIR}/variant.h ${CMAKE_CURRENT_SOURCE_DIR}/coverage_regions.cpp
           ${CMAKE_CURRENT_SOURCE_DIR}/coverage_regions.h
    EXTRA "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}")
find_package(OpenSSL REQUIRED COMPONENTS Crypto)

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
    bench_target.cpp
    baseline.cpp
    cache_entry.cpp
    case_run.cpp
    content_hash.cpp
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
    reference_cache.cpp
    ${reference_version_header}
    row_images.cpp
    run.cpp
    staged_folder.cpp
    stop_signals.cpp
    stress.cpp
    stress_pieces.cpp
    stress_scenes.cpp
    stress_summary.cpp
    stress_toml.cpp
    terminal_text.cpp
    variant.cpp
    worker.cpp
)
target_include_directories(shadecheck_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(shadecheck_harness
    PUBLIC shadecheck_backends shadecheck_reports shadecheck_image_io
    PRIVATE nlohmann_json::nlohmann_json PkgConfig::RE2 OpenSSL::Crypto)
target_compile_definitions(shadecheck_harness PRIVATE SHADECHECK_VERSION="${SHADECHECK_VERSION}")

add_executable(shadecheck main.cpp)
target_link_libraries(shadecheck PRIVATE shadecheck_harness CLI11::CLI11)
target_compile_definitions(shadecheck PRIVATE
    SHADECHECK_VERSION="${SHADECHECK_VERSION}"
    SHADECHECK_SOURCE_CASES="${PROJECT_SOURCE_DIR}/cases")
