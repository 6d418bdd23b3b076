# shadecheck_microbench: Google Benchmark microbenchmarks of the reference's kernels
# (docs/design.md, "Microbenchmarks"). Not part of a run; tests/apps/microbench smoke-tests it.
find_package(benchmark REQUIRED)
add_executable(shadecheck_microbench microbench.cpp)
target_link_libraries(shadecheck_microbench PRIVATE shadecheck_image_io benchmark::benchmark)
