# The `starling` command-line front end.
file(GLOB STARLING_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(starling ${STARLING_CLI_SOURCES})
target_link_libraries(starling PRIVATE starling_core CLI11::CLI11)
target_include_directories(starling PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(TARGET starling_render)
  target_link_libraries(starling PRIVATE starling_render)
  target_compile_definitions(starling PRIVATE STARLING_HAVE_RENDER=1)
endif()
