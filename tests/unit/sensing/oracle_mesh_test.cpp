// The oracle sensor on a mesh: its nearest point at the UAV's altitude, as a
// chain-link-sized circle whose near side touches that point; nothing from
// above the mesh.

#include <gtest/gtest.h>

#include <cmath>

#include "starling/sensing/oracle_sensor.hpp"
#include "starling/sensing/wall_chain.hpp"

namespace starling {
namespace {

ObstacleSpec wall_mesh() {
  // A closed box x in [-10, 10], y in [-1, 1], z in [0, 30], origin at (0, 20, 0).
  ObjTriangles o;
  for (int i = 0; i < 8; ++i) o.vertices.emplace_back(i & 1 ? 10.0 : -10.0, i & 2 ? 1.0 : -1.0, i & 4 ? 30.0 : 0.0);
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    o.triangles.push_back({f[0], f[1], f[2]});
    o.triangles.push_back({f[0], f[2], f[3]});
  }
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
  oracle_estimates(obstacles, 0.0, {4, 15, 35}, 15.0, out);  // above the roof: no cross-section
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace starling
