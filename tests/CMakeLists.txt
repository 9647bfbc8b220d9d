find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests mirror the source tree: tests/unit/<module>/*_test.cpp.
file(GLOB_RECURSE STARLING_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(starling_unit_tests ${STARLING_UNIT_TESTS})
target_link_libraries(starling_unit_tests PRIVATE starling_core GTest::gtest_main)
target_include_directories(starling_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(starling_unit_tests PRIVATE
  STARLING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STARLING_EXE="$<TARGET_FILE:starling>")
add_dependencies(starling_unit_tests starling)
gtest_discover_tests(starling_unit_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)
