#include "starling/render/renderer.hpp"

#include <algorithm>
#include <cstdlib>

#include "osmesa_context.hpp"
#include "overlay.hpp"
#include "gl_shapes.hpp"
#include "scene_pass.hpp"
#include "starling/common/errors.hpp"
#include "starling/render/text_painter.hpp"

namespace starling::render {

std::filesystem::path default_uav_mesh_path() {
  if (const char* dir = std::getenv("STARLING_ASSET_DIR"); dir && *dir) return std::filesystem::path(dir) / "uav.obj";
  return std::filesystem::path(STARLING_ASSET_DIR) / "uav.obj";
}

std::filesystem::path default_font_path() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

namespace {

RenderConfig checked(const RenderConfig& c) {
  if (c.width < 16 || c.height < 16 || c.width > kMaxImageSide || c.height > kMaxImageSide)
    throw InputError("image size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
                     ": each side must be 16.." + std::to_string(kMaxImageSide) + " px");
  if (c.supersample < 1 || c.supersample > 4)
    throw InputError("supersample " + std::to_string(c.supersample) + ": must be 1..4");
  return c;
}

int font_pixels(int image_height) { return std::max(11, image_height / 40); }

}  // namespace

struct Renderer::Impl {
  RenderConfig config;
  SceneMeshes meshes;
  TextPainter text;
  OffscreenContext context;

  explicit Impl(const RenderConfig& c)
      : config(checked(c)),
        meshes{load_obj_mesh(c.uav_mesh), unit_cylinder(48), unit_sphere(16, 32), unit_cube(), unit_octahedron()},
        text(c.font, font_pixels(c.height)),
        context(c.width * c.supersample, c.height * c.supersample) {}
};

Renderer::Renderer(const RenderConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Renderer::~Renderer() = default;

const RenderConfig& Renderer::config() const { return impl_->config; }

void Renderer::render(const SceneSnapshot& scene, const CameraView& view, Image& out) {
  const RenderConfig& c = impl_->config;
  if (view.width != c.width || view.height != c.height)
    throw std::logic_error("Renderer::render: the camera view's size differs from the renderer's");
  impl_->context.begin_frame();
  draw_scene(scene, view, impl_->meshes, c.supersample);
  impl_->context.end_frame();
  downsample_rgba(impl_->context.pixels(), c.width, c.height, c.supersample, out);
  if (c.overlay) draw_overlay(out, scene, impl_->text, grid_spacing(view));
}

Image Renderer::render(const SceneSnapshot& scene, const CameraView& view) {
  Image out;
  render(scene, view, out);
  return out;
}

}  // namespace starling::render
