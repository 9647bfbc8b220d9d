find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per suite; every test is registered with ctest under a label:
#   unit        tests/unit/<module>/*_test.cpp, mirroring src/ (fast)
#   integration tests/integration/*_test.cpp, end-to-end runs of the CLI
#   paper       tests/paper/*_test.cpp, the paper's claims over several seeds (ctest -L paper)
#   python      python/tests/ with pytest (registered in python/CMakeLists.txt)
function(starling_test_suite name dir label)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_link_libraries(${name} PRIVATE starling_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STARLING_EXE="$<TARGET_FILE:starling>")
  add_dependencies(${name} starling)
  # The paper tests share cached runs on disk: run them one at a time.
  set(serial FALSE)
  if(label STREQUAL "paper")
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS ${label} RUN_SERIAL ${serial}
    DISCOVERY_TIMEOUT 120)
endfunction()

starling_test_suite(starling_unit_tests unit unit)
starling_test_suite(starling_integration_tests integration integration)
starling_test_suite(starling_paper_tests paper paper)
# Its own binary: it replaces the global operator new to count allocations.
starling_test_suite(starling_alloc_tests alloc unit)
# Layers.* reads the layer graph that the CMake files declare.
target_compile_definitions(starling_unit_tests PRIVATE STARLING_LAYERS_FILE="${CMAKE_BINARY_DIR}/layers.txt")

# The renderer's tests (tests/unit/render/, tests/integration/frames_test.cpp) need starling_render.
if(TARGET starling_render)
  target_link_libraries(starling_unit_tests PRIVATE starling_render)
  target_link_libraries(starling_integration_tests PRIVATE starling_render)  # stb_image to decode frames
  target_compile_definitions(starling_integration_tests PRIVATE STARLING_HAVE_RENDER=1)
else()
  get_target_property(unit_sources starling_unit_tests SOURCES)
  list(FILTER unit_sources EXCLUDE REGEX "/unit/render/")
  set_property(TARGET starling_unit_tests PROPERTY SOURCES ${unit_sources})
endif()

# The MPI sweep against the threaded one (label mpi; needs mpirun from openmpi-bin).
if(STARLING_MPI)
  find_program(STARLING_MPIRUN mpirun REQUIRED)
  add_test(NAME sweep_mpi_matches_threads
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/sweep_mpi_test.sh $<TARGET_FILE:starling> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi)
  set_tests_properties(sweep_mpi_matches_threads PROPERTIES LABELS mpi TIMEOUT 300)
endif()

# `starling view` in headless Chromium (label browser): tests/browser/view_page_test.js drives
# Debian's chromium over the DevTools protocol with Node's built-ins; both come from scripts/setup.
# The script exits 77 (skipped) only when chromium is not installed.
if(TARGET starling_render)
  find_program(STARLING_NODE NAMES node nodejs)
  if(STARLING_NODE)
    add_test(NAME view_page
      COMMAND ${STARLING_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/view_page_test.js $<TARGET_FILE:starling>
              ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/view_page)
  else()
    add_test(NAME view_page COMMAND ${CMAKE_COMMAND} -E echo "SKIP: node not found (scripts/setup installs nodejs)")
    set_tests_properties(view_page PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP:")
  endif()
  set_tests_properties(view_page PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()

# GCC 12 warns "may be used uninitialized" inside libstdc++'s <regex> when it is
# built with -fsanitize=address (a false positive in the library's own code);
# the schema test parses docs/FORMATS.md with std::regex.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/unit/metrics/run_schema_test.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
