#pragma once
// The off-screen renderer: OSMesa (Mesa's software GL, llvmpipe) draws a
// SceneSnapshot with legacy fixed-function OpenGL into memory, at
// `supersample` x the image size, and the result is box-filtered down
// (anti-aliasing) and gets its text overlay. Headless: no display, no GPU.
// Deterministic: the same snapshot and view give byte-identical images.
//
// What is drawn (colours in palette.hpp, docs/RENDERING.md): the ground grid,
// obstacles, UAVs from the OBJ asset oriented by heading psi and flight-path
// angle atan2(hdot, V) and coloured by mode, fading trails, the leader marker,
// the watched UAV's ray fan, and the overlay (time, scenario, controller,
// order, safety, grid scale, legend). UAVs and the leader are drawn at least
// ~16 px across: when the camera is far they are scaled up to stay visible.
//
// A Renderer owns one GL context; use it from one thread at a time.

#include <filesystem>
#include <memory>

#include "starling/render/camera.hpp"
#include "starling/render/image.hpp"
#include "starling/render/scene_snapshot.hpp"

namespace starling::render {

/// assets/uav.obj of the source tree, or $STARLING_ASSET_DIR/uav.obj when that is set.
std::filesystem::path default_uav_mesh_path();
/// DejaVu Sans from fonts-dejavu-core.
std::filesystem::path default_font_path();

struct RenderConfig {
  int width = 1280;     ///< px, final image
  int height = 720;     ///< px
  int supersample = 2;  ///< 1..4: render at this multiple of the size, then box-filter down
  std::filesystem::path uav_mesh = default_uav_mesh_path();
  std::filesystem::path font = default_font_path();
  bool overlay = true;  ///< draw the text overlay and legend
};

/// Largest accepted image side, px (before supersampling).
inline constexpr int kMaxImageSide = 8192;

class Renderer {
 public:
  /// Loads the assets and creates the GL context. Throws InputError naming the
  /// file for a missing or malformed asset, or for a size OSMesa cannot render;
  /// std::runtime_error if OSMesa cannot create a context.
  explicit Renderer(const RenderConfig& config);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderConfig& config() const;
  /// Draws the snapshot seen through `view` (whose size must be the config's) into `out`.
  void render(const SceneSnapshot& scene, const CameraView& view, Image& out);
  Image render(const SceneSnapshot& scene, const CameraView& view);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::render
