# Benchmarks: build with the release preset, run ./build/release/bench/bench_numerics.
add_executable(bench_numerics bench_numerics.cpp)
target_link_libraries(bench_numerics PRIVATE fieldguide benchmark::benchmark)
