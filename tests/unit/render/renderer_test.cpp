// Pixel checks of fixed scenes: a cylinder under the top camera, the sky of a
// level camera, image size, and byte-identical output for the same state.

#include "starling/render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "starling/common/errors.hpp"
#include "starling/render/palette.hpp"
#include "starling/render/png_writer.hpp"
#include "support/box_mesh.hpp"

namespace starling::render {
namespace {

SceneSnapshot one_cylinder() {
  SceneSnapshot s;
  s.scenario = "unit";
  s.controller = "none";
  ObstacleView c;
  c.shape = ShapeType::cylinder;
  c.center = {20.0, -5.0, 10.0};
  c.radius = 6.0;
  c.z_min = 0.0;
  c.z_max = 20.0;
  s.obstacles.push_back(c);
  return s;
}

RenderConfig small_config() {
  RenderConfig c;
  c.width = 320;
  c.height = 180;
  return c;
}

std::array<int, 3> pixel(const Image& im, double x, double y) {
  const std::uint8_t* p = im.at(static_cast<int>(x), static_cast<int>(y));
  return {p[0], p[1], p[2]};
}

void expect_near(const std::array<int, 3>& got, const Colour& want, int tolerance, const char* what) {
  const auto w = want.bytes();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[static_cast<std::size_t>(k)], w[static_cast<std::size_t>(k)], tolerance) << what << " channel " << k;
}

/// The most common colour of an n x n block (grid lines cross some of its pixels).
std::array<int, 3> dominant(const Image& im, int x0, int y0, int n) {
  std::map<std::array<int, 3>, int> counts;
  for (int y = y0; y < y0 + n; ++y)
    for (int x = x0; x < x0 + n; ++x) ++counts[pixel(im, x, y)];
  return std::max_element(counts.begin(), counts.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
}

TEST(Renderer, TopCameraSeesTheCylinderTopAtItsProjectedCentreAndGroundInTheCorner) {
  Renderer renderer(small_config());
  const SceneSnapshot scene = one_cylinder();
  const CameraView view = frame_camera(CameraSpec::parse("top"), scene, 320, 180);
  const Image im = renderer.render(scene, view);
  ASSERT_EQ(im.width, 320);
  ASSERT_EQ(im.height, 180);
  ASSERT_EQ(im.rgb.size(), 320u * 180u * 3u);

  // The centre of the top cap projects inside the image; there the cap faces up.
  const Vec3 c = view.project({20.0, -5.0, 20.0});
  ASSERT_GT(c.x(), 0);
  ASSERT_LT(c.x(), 320);
  ASSERT_GT(c.y(), 0);
  ASSERT_LT(c.y(), 180);
  expect_near(pixel(im, c.x(), c.y()), lit(kObstacle, Vec3::UnitZ()), 2, "cylinder top");
  // The corners lie outside the disc: bare ground (top right: the overlay is at the left and bottom).
  expect_near(dominant(im, im.width - 12, 3, 9), kGround, 0, "ground corner");
}

TEST(Renderer, TopCameraSeesAMeshRoofAndTheGround) {
  // A 12 x 12 x 15 m box from an OBJ-like triangle list, its origin on the ground at h = 3.
  const ObjTriangles box = test::box_mesh({-6, -6, 0}, {6, 6, 15});
  SceneSnapshot scene = one_cylinder();
  scene.obstacles.clear();
  ObstacleView m;
  m.shape = ShapeType::mesh;
  m.center = {20.0, -5.0, 3.0};
  m.mesh = make_mesh_geometry(box, "box.obj", 0.0, 1.0);
  scene.obstacles.push_back(m);
  scene.ground = 3.0;
  Renderer renderer(small_config());
  const CameraView view = frame_camera(CameraSpec::parse("top"), scene, 320, 180);
  const Image im = renderer.render(scene, view);
  const Vec3 c = view.project({20.0, -5.0, 18.0});
  expect_near(pixel(im, c.x(), c.y()), lit(kObstacle, Vec3::UnitZ()), 2, "mesh roof");
  expect_near(dominant(im, im.width - 12, 3, 9), kGround, 0, "ground corner");
}

TEST(Renderer, ImageIsNotMirrored) {
  // An obstacle east of the centre appears right of it in the top view (x right, y up).
  SceneSnapshot scene = one_cylinder();
  ObstacleView east = scene.obstacles.front();
  east.center = {60.0, -5.0, 10.0};
  east.moving = true;
  scene.obstacles.push_back(east);
  Renderer renderer(small_config());
  const CameraView view = frame_camera(CameraSpec::parse("top"), scene, 320, 180);
  const Image im = renderer.render(scene, view);
  const Vec3 a = view.project({20.0, -5.0, 20.0}), b = view.project({60.0, -5.0, 20.0});
  EXPECT_LT(a.x(), b.x());
  expect_near(pixel(im, b.x(), b.y()), lit(kThreat, Vec3::UnitZ()), 2, "moving obstacle");
  // Mirrored vertically, the top of the image would show what is at the bottom.
  SceneSnapshot north = one_cylinder();
  north.obstacles.front().center = {20.0, 40.0, 10.0};
  north.obstacles.push_back(one_cylinder().obstacles.front());
  const CameraView nv = frame_camera(CameraSpec::parse("top"), north, 320, 180);
  const Image ni = renderer.render(north, nv);
  const Vec3 n = nv.project({20.0, 40.0, 20.0});
  EXPECT_LT(n.y(), 90.0);
  expect_near(pixel(ni, n.x(), n.y()), lit(kObstacle, Vec3::UnitZ()), 2, "north cylinder");
}

TEST(Renderer, LevelCameraShowsSkyAboveTheHorizon) {
  Renderer renderer(small_config());
  const SceneSnapshot scene = one_cylinder();
  CameraView view;
  view.width = 320;
  view.height = 180;
  view.eye = {-40.0, -5.0, 10.0};
  view.target = {20.0, -5.0, 10.0};
  const Image im = renderer.render(scene, view);
  expect_near(pixel(im, im.width - 1, 0), kSky, 0, "sky corner");
  // Straight ahead is the cylinder's side, facing -x.
  const Vec3 c = view.project({14.0, -5.0, 10.0});
  expect_near(pixel(im, c.x(), c.y()), lit(kObstacle, -Vec3::UnitX()), 3, "cylinder side");
}

SceneSnapshot busy_scene() {
  SceneSnapshot s = one_cylinder();
  s.t = 3.25;
  s.order = 0.875;
  s.safety = 0.5;
  for (int i = 0; i < 6; ++i) {
    UavView u;
    u.position = {2.0 * i, 1.5 * i, 8.0 + i};
    u.psi = 0.3 * i;
    u.V = 10.0;
    u.hdot = i - 2.0;
    u.mode = static_cast<Mode>(i % 3);
    s.uavs.push_back(u);
    s.trails.push_back({u.position - Vec3(3, 0, 0), u.position - Vec3(2, 0.2, 0), u.position - Vec3(1, 0.1, 0)});
  }
  s.leader = Vec3(12.0, 10.0, 12.0);
  s.watched_uav = 2;
  s.rays = {{Vec3(14.0, -5.0, 10.0), true}, {Vec3(4.0, 18.0, 10.0), false}};
  return s;
}

TEST(Renderer, SameStateGivesIdenticalImagesAndPngBytes) {
  const SceneSnapshot scene = busy_scene();
  Renderer a(small_config());
  for (const char* camera : {"chase", "orbit", "top", "fixed:-30,-30,40"}) {
    const CameraView view = frame_camera(CameraSpec::parse(camera), scene, 320, 180);
    const Image first = a.render(scene, view);
    const Image second = a.render(scene, view);
    EXPECT_EQ(first.rgb, second.rgb) << camera;
    EXPECT_EQ(encode_png(first), encode_png(second)) << camera;
    // A second renderer (a fresh GL context) agrees too.
    Renderer b(small_config());
    EXPECT_EQ(b.render(scene, view).rgb, first.rgb) << camera;
  }
}

TEST(Renderer, UavsTakeTheirModeColour) {
  SceneSnapshot scene;
  UavView u;
  u.position = {0, 0, 10};
  u.V = 10;
  u.mode = Mode::evasion;
  scene.uavs.push_back(u);
  RenderConfig config = small_config();
  config.overlay = false;
  Renderer renderer(config);
  CameraView view;  // a close map view: 2 m from top to bottom
  view.width = 320;
  view.height = 180;
  view.orthographic = true;
  view.half_height = 1.0;
  view.eye = {0, 0, 50};
  view.target = {0, 0, 0};
  view.up = Vec3::UnitY();
  view.near_plane = 1;
  view.far_plane = 100;
  const Image im = renderer.render(scene, view);
  // Mid-chord on the left wing (heading +x, so left is +y), which faces up.
  const Vec3 p = view.project({0.02, 0.4, 10.05});
  expect_near(pixel(im, p.x(), p.y()), lit(mode_colour(Mode::evasion), Vec3::UnitZ()), 4, "wing");
  // Turned to psi = 90 deg the wing is now on the -x side.
  scene.uavs[0].psi = kPi / 2;
  const Image turned = renderer.render(scene, view);
  const Vec3 q = view.project({-0.4, 0.02, 10.05});
  expect_near(pixel(turned, q.x(), q.y()), lit(mode_colour(Mode::evasion), Vec3::UnitZ()), 4, "turned wing");
  const Vec3 r = view.project({0.1, 0.65, 10.0});  // ahead of the nose now: bare ground
  expect_near(pixel(turned, r.x(), r.y()), kGround, 0, "ahead of the nose");
}

TEST(Renderer, RejectsSizesOutOfRange) {
  RenderConfig c = small_config();
  c.width = 8;
  EXPECT_THROW(Renderer{c}, InputError);
  c = small_config();
  c.supersample = 5;
  EXPECT_THROW(Renderer{c}, InputError);
}

}  // namespace
}  // namespace starling::render
