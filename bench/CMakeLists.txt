find_package(benchmark REQUIRED)
add_executable(bench-fractional bench_fractional.cpp)
target_link_libraries(bench-fractional PRIVATE fracdem benchmark::benchmark fracdem_warnings)
add_custom_target(benchmarks DEPENDS bench-fractional)
