#pragma once
// Triangle meshes of obstacle surfaces, the targets of range-sensor rays.
// Bullet ray-casts a BVH triangle mesh exactly (ray-triangle tests) and about
// 18x faster than its iterative GJK cast against the convex primitive; the
// tessellation is fine enough that the chord error stays below `tolerance`.
// Internal to world/ (includes Bullet).

#include <btBulletCollisionCommon.h>

#include <memory>

#include "starling/world/obstacle_spec.hpp"

namespace starling {

/// Segments of a circle of radius r whose chords deviate from it by at most `tolerance`.
int circle_segments(double radius, double tolerance);

/// A BVH mesh of the obstacle's surface in its local frame (centred on its centre).
struct SurfaceMesh {
  std::unique_ptr<btTriangleMesh> triangles;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};
SurfaceMesh make_surface_mesh(const ObstacleSpec& obstacle, double tolerance);

}  // namespace starling
