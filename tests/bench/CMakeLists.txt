# Benchmarks (Google Benchmark). Built with the tests, run by scripts/bench; never in CTest.
find_package(benchmark REQUIRED)
add_executable(bench_plant bench_plant.cpp)
target_link_libraries(bench_plant PRIVATE auv_plant auv_maneuver benchmark::benchmark_main)
