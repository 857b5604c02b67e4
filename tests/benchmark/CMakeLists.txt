# Google Benchmark binaries (not run by ctest: speed is measured here, never in timed tests).
find_package(benchmark REQUIRED)
add_executable(force_law_benchmark force_law_benchmark.cc)
target_link_libraries(force_law_benchmark PRIVATE terradyn_core benchmark::benchmark)
