# Fuzz targets (clang + libFuzzer). Configure with
#   CXX=clang++ cmake -S . -B build-fuzz -DSTARLING_FUZZ=ON -DSTARLING_BUILD_TESTS=OFF -DSTARLING_BUILD_RENDER=OFF
# and run scripts/fuzz (docs/RELIABILITY.md).
add_executable(scenario_loader_fuzz scenario_loader_fuzz.cpp)
target_link_libraries(scenario_loader_fuzz PRIVATE starling_core)
target_link_options(scenario_loader_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(run_dir_reader_fuzz run_dir_reader_fuzz.cpp)
target_link_libraries(run_dir_reader_fuzz PRIVATE starling_core)
target_link_options(run_dir_reader_fuzz PRIVATE -fsanitize=fuzzer)
