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

/// A BVH mesh of a unit shape's surface (cylinder: radius 1, half-height 1;
/// sphere: radius 1; box: half-extents 1), wound outward. Obstacles share it
/// through a btScaledBvhTriangleMeshShape that scales it to their dimensions:
/// one BVH per shape type instead of one per obstacle.
struct SurfaceMesh {
  std::unique_ptr<btTriangleMesh> triangles;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};
/// Spheres use at most this many segments per ring: they have ~segments^2
/// triangles (512 x 256 rings is 262k, about 40 MB; uncapped, a 60 m sphere took
/// 2,500 segments and 490 MB). Beyond it (radii over about 10 m at the default
/// tolerance) a sphere's chord error is r (1 - cos(pi / 512)).
inline constexpr int kMaxSphereSegments = 512;
SurfaceMesh make_unit_surface_mesh(ShapeType shape, int segments);

/// The scale that maps the unit mesh of o's shape onto o.
btVector3 surface_scale(const ObstacleSpec& o);

}  // namespace starling
