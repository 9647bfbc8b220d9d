# The `starling` command-line front end.
add_executable(starling
  main.cpp compare_command.cpp frame_output.cpp plot_command.cpp render_command.cpp report_command.cpp
  run_command.cpp stats_command.cpp sweep_command.cpp view_command.cpp)
target_link_libraries(starling PRIVATE starling_sweep CLI11::CLI11)
target_include_directories(starling PRIVATE ${PROJECT_SOURCE_DIR}/src)
if(TARGET starling_render)
  target_link_libraries(starling PRIVATE starling_render)
  target_compile_definitions(starling PRIVATE STARLING_HAVE_RENDER=1)
  set_property(GLOBAL APPEND PROPERTY STARLING_LAYERS "starling cli starling_sweep,starling_render")
else()
  set_property(GLOBAL APPEND PROPERTY STARLING_LAYERS "starling cli starling_sweep")
endif()
