cmake_minimum_required(VERSION 3.25)
project(starling VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STARLING_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STARLING_BUILD_RENDER "Build the OSMesa off-screen renderer" ON)
option(STARLING_WERROR "Treat warnings in Starling's own code as errors" ON)
option(STARLING_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(STARLING_BUILD_BENCH "Build the Google Benchmark targets in bench/ (needs libbenchmark-dev)" ON)
option(STARLING_MPI "Build the MPI driver of `starling sweep` (needs libopenmpi-dev)" OFF)
option(STARLING_TSAN "Build with ThreadSanitizer (clang; scripts/tsan)" OFF)
option(STARLING_FUZZ "Build the libFuzzer targets (needs clang); instruments all of Starling" OFF)
option(STARLING_BUILD_PYTHON "Build the `starling` Python module into build/python/ when pybind11 is found" ON)

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: the .pc file adds -DBT_USE_DOUBLE_PRECISION, which must match the library.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
find_package(tinyobjloader REQUIRED)  # OBJ meshes: obstacles (world) and the renderer's UAV
# xxHash (XXH3): the simulation State hash (sim/state_hash.cpp).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
if(STARLING_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Determinism: no FMA contraction, no fast-math, no -march=native (docs/MODEL.md, "Determinism").
add_library(starling_flags INTERFACE)
target_compile_options(starling_flags INTERFACE -ffp-contract=off -Wall -Wextra -Wpedantic
  $<$<BOOL:${STARLING_WERROR}>:-Werror>)
# Sanitizer and fuzzing builds keep line tables only (-g1): the reports' stack
# traces still name file and line, and it compiles much faster than full debug
# information on the Eigen-, YAML- and JSON-heavy sources (CI's time budget).
# They optimise at -O1, as the sanitizers' own documentation suggests: about 40 %
# less compile time per source than -O2 (simulation.cpp under ASan with gcc 12:
# 16 s against 28 s), for slower tests that CI runs for far less time than it
# spends compiling.
if(STARLING_SANITIZE OR STARLING_TSAN OR STARLING_FUZZ)
  string(REPLACE "-g" "-g1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
  string(REPLACE "-O2" "-O1" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
endif()
if(STARLING_SANITIZE)
  target_compile_options(starling_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  target_link_options(starling_flags INTERFACE -fsanitize=address,undefined)
endif()
if(STARLING_TSAN)
  target_compile_options(starling_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(starling_flags INTERFACE -fsanitize=thread)
endif()
if(STARLING_FUZZ)
  target_compile_options(starling_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(starling_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)          # starling_core: the simulation library
if(STARLING_BUILD_RENDER)
  add_subdirectory(render)     # starling_render: OSMesa off-screen renderer
endif()
add_subdirectory(src/cli)      # the `starling` executable
add_subdirectory(bench)        # benchmarks; bench/CMakeLists.txt honours STARLING_BUILD_BENCH
if(STARLING_FUZZ)
  add_subdirectory(fuzz)       # libFuzzer targets
endif()

# The layer graph (name, folders, layers it depends on), read by the unit test Layers.*.
get_property(starling_layers GLOBAL PROPERTY STARLING_LAYERS)
list(JOIN starling_layers "\n" starling_layers)
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layers.txt CONTENT "${starling_layers}\n")

if(STARLING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The `starling` Python package (docs/PYTHON.md), if pybind11 is found; after enable_testing()
# so that its pytest suite is registered.
if(STARLING_BUILD_PYTHON)
  add_subdirectory(python)     # the `starling` Python package (docs/PYTHON.md), if pybind11 is found
endif()
