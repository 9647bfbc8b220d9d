# Benchmarks (Google Benchmark), one target per subject. Results: docs/PERFORMANCE.md.
if(NOT STARLING_BUILD_BENCH)
  return()
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (libbenchmark-dev): benchmarks are not built")
  return()
endif()

# The simulation core: full steps at several swarm sizes and the phases that dominate them.
add_executable(starling_bench core_bench.cpp)
target_link_libraries(starling_bench PRIVATE starling_core benchmark::benchmark)
target_compile_definitions(starling_bench PRIVATE STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET starling_render)
  add_executable(starling_render_bench render_bench.cpp)
  target_link_libraries(starling_render_bench PRIVATE starling_render benchmark::benchmark)
  target_compile_definitions(starling_render_bench PRIVATE STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
