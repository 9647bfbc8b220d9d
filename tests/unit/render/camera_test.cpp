// Camera specs and the views they give: chase keeps the whole swarm in view,
// top fits every obstacle, projection conventions.

#include "starling/render/camera.hpp"

#include <gtest/gtest.h>

#include "starling/common/errors.hpp"

namespace starling::render {
namespace {

SceneSnapshot swarm(int n, double spread) {
  SceneSnapshot s;
  for (int i = 0; i < n; ++i) {
    UavView u;
    u.position = {100.0 + spread * std::cos(i * 1.3), 50.0 + spread * std::sin(i * 0.7), 40.0 + 0.2 * spread * std::sin(i * 2.1)};
    u.psi = 0.6;
    u.V = 12.0;
    s.uavs.push_back(u);
  }
  s.leader = Vec3(105.0, 55.0, 42.0);
  return s;
}

bool inside(const CameraView& v, const Vec3& p) {
  const Vec3 q = v.project(p);
  return q.x() >= 0 && q.x() <= v.width && q.y() >= 0 && q.y() <= v.height && q.z() > 0 && q.z() < 1;
}

TEST(CameraSpec, ParsesEveryKind) {
  EXPECT_EQ(CameraSpec::parse("chase").kind, CameraKind::chase);
  EXPECT_EQ(CameraSpec::parse("orbit").kind, CameraKind::orbit);
  EXPECT_EQ(CameraSpec::parse("top").kind, CameraKind::top);
  const CameraSpec f = CameraSpec::parse("fixed:1.5,-2,30");
  EXPECT_EQ(f.kind, CameraKind::fixed);
  EXPECT_EQ(f.position, Vec3(1.5, -2, 30));
  EXPECT_EQ(f.name(), "fixed");
}

TEST(CameraSpec, RejectsUnknownTextWithTheText) {
  for (const char* bad : {"side", "fixed:1,2", "fixed:1,2,x", "fixed:1,2,3,4", "fixed:", ""}) {
    try {
      CameraSpec::parse(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("--camera ") + bad), std::string::npos) << e.what();
    }
  }
}

TEST(CameraView, ChaseKeepsEveryUavAndTheLeaderInView) {
  for (double spread : {1.0, 20.0, 150.0}) {
    const SceneSnapshot s = swarm(50, spread);
    for (const char* c : {"chase", "orbit"}) {
      const CameraView v = frame_camera(CameraSpec::parse(c), s, 1280, 720);
      for (const UavView& u : s.uavs) EXPECT_TRUE(inside(v, u.position)) << c << " spread " << spread;
      EXPECT_TRUE(inside(v, *s.leader)) << c;
      EXPECT_GE(v.eye.z(), 2.0);
    }
  }
}

TEST(CameraView, ChaseLooksAlongTheSwarmsVelocity) {
  const SceneSnapshot s = swarm(10, 5.0);
  const CameraView v = frame_camera(CameraSpec::parse("chase"), s, 1280, 720);
  const Vec3 look = (v.target - v.eye).normalized();
  EXPECT_GT(look.head<2>().normalized().dot(Vec2(std::cos(0.6), std::sin(0.6))), 0.999);
  EXPECT_LT(look.z(), 0.0);  // from above
}

TEST(CameraView, TopFitsObstaclesAndSwarm) {
  SceneSnapshot s = swarm(20, 10.0);
  ObstacleView o;
  o.center = {-50, 200, 100};
  o.radius = 10;
  o.z_min = -50;
  o.z_max = 400;
  s.obstacles.push_back(o);
  const CameraView v = frame_camera(CameraSpec::parse("top"), s, 640, 360);
  EXPECT_TRUE(v.orthographic);
  for (const UavView& u : s.uavs) EXPECT_TRUE(inside(v, u.position));
  EXPECT_TRUE(inside(v, {-60, 210, 400}));
  EXPECT_TRUE(inside(v, {-40, 190, 0}));
  // Map convention: +x to the right, +y up.
  EXPECT_LT(v.project({0, 0, 0}).x(), v.project({10, 0, 0}).x());
  EXPECT_GT(v.project({0, 0, 0}).y(), v.project({0, 10, 0}).y());
}

TEST(CameraView, FixedCameraStandsStillAndLooksAtTheCentroid) {
  const SceneSnapshot s = swarm(5, 2.0);
  const CameraView v = frame_camera(CameraSpec::parse("fixed:0,0,50"), s, 800, 600);
  EXPECT_EQ(v.eye, Vec3(0, 0, 50));
  const Vec3 centre = v.project(v.target);
  EXPECT_NEAR(centre.x(), 400.0, 1e-6);
  EXPECT_NEAR(centre.y(), 300.0, 1e-6);
}

TEST(CameraView, EmptySceneStillGivesAFiniteView) {
  const SceneSnapshot s;
  for (const char* c : {"chase", "orbit", "top", "fixed:0,0,0"}) {
    const CameraView v = frame_camera(CameraSpec::parse(c), s, 320, 200);
    EXPECT_TRUE(all_finite(v.eye) && all_finite(v.target)) << c;
    EXPECT_TRUE(v.projection_matrix().allFinite() && v.view_matrix().allFinite()) << c;
  }
}

}  // namespace
}  // namespace starling::render
