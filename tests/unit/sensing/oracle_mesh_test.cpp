// The oracle sensor on a mesh: its nearest point at the UAV's altitude, as a
// chain-link-sized circle whose near side touches that point; from above the
// mesh, the cross-section nearest the UAV's altitude.

#include <gtest/gtest.h>

#include <cmath>

#include "starling/sensing/oracle_sensor.hpp"
#include "starling/sensing/wall_chain.hpp"
#include "support/box_mesh.hpp"

namespace starling {
namespace {

ObstacleSpec wall_mesh() {
  // A closed box x in [-10, 10], y in [-1, 1], z in [0, 30], origin at (0, 20, 0).
  const ObjTriangles o = test::box_mesh({-10, -1, 0}, {10, 1, 30});
  ObstacleSpec s;
  s.shape = ShapeType::mesh;
  s.center = {0, 20, 0};
  s.mesh = make_mesh_geometry(o, "wall.obj", 0.0, 1.0);
  return s;
}

TEST(OracleMesh, ANearestPointEstimateTouchesTheFace) {
  const std::vector<ObstacleSpec> obstacles{wall_mesh()};
  std::vector<ObstacleEstimate> out;
  oracle_estimates(obstacles, 0.0, {4, 15, 10}, 15.0, out);  // 4 m short of the face at y = 19
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance - out[0].radius, 4.0, 1e-12);
  EXPECT_NEAR(out[0].radius, kChainLinkRadius, 1e-12);
  EXPECT_NEAR(out[0].bearing, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(out[0].bottom, 0.0);
  EXPECT_DOUBLE_EQ(out[0].top, 30.0);
  // 5 m above the roof: the cross-section just under it, with the same span.
  oracle_estimates(obstacles, 0.0, {4, 15, 35}, 15.0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance - out[0].radius, 4.0, 1e-9);
  EXPECT_DOUBLE_EQ(out[0].top, 30.0);
}

}  // namespace
}  // namespace starling
