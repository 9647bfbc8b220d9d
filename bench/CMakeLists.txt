# Google Benchmark binaries (Debian's libbenchmark-dev). Build with
#   cmake --build build --target starling_bench && build/bench/starling_bench
find_package(benchmark REQUIRED)

add_executable(starling_bench core_bench.cpp)
target_link_libraries(starling_bench PRIVATE starling_core benchmark::benchmark)
target_compile_definitions(starling_bench PRIVATE STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
