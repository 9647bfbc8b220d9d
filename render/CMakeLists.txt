# starling_render: the OSMesa off-screen renderer (docs/RENDERING.md).
# System packages only: libosmesa6-dev, libstb-dev (OBJ files are read by starling_core), zlib.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # headers in /usr/include/stb, stb_truetype from libstb
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

starling_layer(starling_render FOLDERS render
  SOURCES src/camera.cpp src/frame_sequence.cpp src/gl_shapes.cpp src/image.cpp src/mesh.cpp src/osmesa_context.cpp
          src/overlay.cpp src/png_encode.cpp src/png_writer.cpp src/recorded_run.cpp src/renderer.cpp
          src/scene_pass.cpp src/scene_snapshot.cpp src/snapshot_from_simulation.cpp src/text_painter.cpp
          src/trail_history.cpp src/video.cpp src/web_page.cpp src/web_replay.cpp
  DEPENDS starling_report Threads::Threads
  PRIVATE PkgConfig::OSMESA PkgConfig::STB ZLIB::ZLIB)
target_include_directories(starling_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(starling_render PRIVATE STARLING_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# three.js for `starling view`, read when the page is written (not needed to build). Debian's
# libjs-three installs it in /usr/share/javascript/three; without it `view` says how to get it.
find_path(STARLING_THREE_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH
  DOC "Folder of three.min.js and examples/js/controls/OrbitControls.js (Debian: libjs-three)")
if(NOT STARLING_THREE_DIR)
  message(STATUS "three.js (libjs-three) not found: `starling view` will report it missing until it is installed")
  set(STARLING_THREE_DIR_USED /usr/share/javascript/three)
else()
  set(STARLING_THREE_DIR_USED ${STARLING_THREE_DIR})
endif()
target_compile_definitions(starling_render PRIVATE STARLING_THREE_DIR="${STARLING_THREE_DIR_USED}")
# stb_image_write's implementation is third-party code compiled in this one file: no warnings for it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/png_encode.cpp PROPERTIES COMPILE_OPTIONS "-w")
