// The UAV asset loads with the documented size; missing or malformed assets
// give an InputError that names the file.

#include "starling/render/mesh.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "starling/common/errors.hpp"
#include "starling/render/renderer.hpp"
#include "support/test_support.hpp"

namespace starling::render {
namespace {

using test::scratch_dir;
using test::source_path;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::filesystem::path write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

TEST(UavMesh, ShippedAssetIsAFixedWingOfOneAndAHalfMetreSpan) {
  const TriangleMesh m = load_obj_mesh(source_path("assets/uav.obj"));
  EXPECT_NEAR(m.span, 1.5, 1e-3);
  EXPECT_GT(m.vertex_count(), 100);
  EXPECT_EQ(m.vertex_count() % 3, 0);
  EXPECT_EQ(m.normals.size(), m.positions.size());
  float x_min = 1e9f, x_max = -1e9f;
  for (std::size_t i = 0; i < m.positions.size(); i += 3) {
    x_min = std::min(x_min, m.positions[i]);
    x_max = std::max(x_max, m.positions[i]);
  }
  EXPECT_GT(x_max, 0.4f);   // nose forward (+x)
  EXPECT_LT(x_min, -0.5f);  // tail behind
}

TEST(UavMesh, DefaultPathIsTheShippedAsset) {
  EXPECT_EQ(std::filesystem::weakly_canonical(default_uav_mesh_path()),
            std::filesystem::weakly_canonical(source_path("assets/uav.obj")));
}

TEST(UavMesh, MissingFileIsNamed) {
  const auto file = scratch_dir() / "nope.obj";
  const std::string msg = error_of([&] { load_obj_mesh(file); });
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
}

TEST(UavMesh, FileWithoutFacesIsNamed) {
  const auto file = write(scratch_dir() / "garbage.obj", "this is not\na wavefront file\n");
  const std::string msg = error_of([&] { load_obj_mesh(file); });
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("no faces"), std::string::npos) << msg;
}

TEST(UavMesh, FaceIndexOutOfRangeIsNamed) {
  const auto file = write(scratch_dir() / "bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  const std::string msg = error_of([&] { load_obj_mesh(file); });
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed OBJ"), std::string::npos) << msg;
}

TEST(UavMesh, FlatMeshWithoutSpanIsRejected) {
  const auto file = write(scratch_dir() / "flat.obj", "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n");
  const std::string msg = error_of([&] { load_obj_mesh(file); });
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
}

TEST(UavMesh, RendererNamesABadMeshOrFont) {
  RenderConfig c;
  c.width = 64;
  c.height = 64;
  c.uav_mesh = scratch_dir() / "missing.obj";
  std::string msg = error_of([&] { Renderer r(c); });
  EXPECT_NE(msg.find(c.uav_mesh.string()), std::string::npos) << msg;

  c.uav_mesh = default_uav_mesh_path();
  c.font = write(scratch_dir("font") / "broken.ttf", "not a font at all");
  msg = error_of([&] { Renderer r(c); });
  EXPECT_NE(msg.find(c.font.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("TrueType"), std::string::npos) << msg;
}

}  // namespace
}  // namespace starling::render
