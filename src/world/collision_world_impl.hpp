#pragma once
// Internal to world/: the Bullet objects behind CollisionWorld, shared by
// collision_world.cpp (obstacles, UAV bodies, rays, contacts) and
// ground_and_margins.cpp (the ground plane, the margin spheres of meshes).

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btScaledBvhTriangleMeshShape.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "starling/world/collision_world.hpp"
#include "world/surface_mesh.hpp"

namespace starling {

namespace world_internal {


// Collision filter groups. Physical obstacle shapes take part in no pair
// tests (they are ray targets only); zones are tested against UAV bodies.
// A mesh's zone is its own triangles tested against the UAV body grown by the
// safety margin (kGroupUavMargin): the same set of positions as the mesh
// inflated by the margin, computed exactly by sphere-triangle tests.
constexpr int kGroupUav = 1 << 0;
constexpr int kGroupObstacle = 1 << 1;
constexpr int kGroupZone = 1 << 2;
constexpr int kGroupUavMargin = 1 << 3;
constexpr int kGroupMeshZone = 1 << 4;

// User index encoding: UAVs are >= 0, obstacle objects -(index + 1).
inline int obstacle_tag(int index) { return -(index + 1); }

inline btVector3 to_bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

/// Bullet's near callback, run only for pairs whose bounds (each object's
/// AABB grown by the contact threshold) overlap now. The broadphase's leaves
/// are stretched ahead of the UAVs (velocity prediction), so its pairs are a
/// superset; a pair whose bounds are apart can have no contact, and its
/// manifolds are emptied as the narrowphase would have emptied them.
void near_callback_of_overlapping_bounds(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                                         const btDispatcherInfo& info);

}  // namespace world_internal

struct CollisionWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  std::vector<ObstacleSpec> specs;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  // Ray targets when tessellated: one unit mesh per shape type, scaled per obstacle.
  std::vector<SurfaceMesh> unit_meshes;  // index = ShapeType
  std::vector<std::unique_ptr<btScaledBvhTriangleMeshShape>> scaled_meshes;
  // Mesh obstacles: their own triangles and BVH, ray target and zone alike.
  std::vector<std::unique_ptr<btTriangleMesh>> obj_triangles;
  std::vector<std::unique_ptr<btBvhTriangleMeshShape>> obj_shapes;
  std::vector<std::unique_ptr<btCollisionObject>> obstacle_objects;  // physical, index = obstacle
  std::vector<std::unique_ptr<btCollisionObject>> zone_objects;      // inflated, index = obstacle
  std::vector<btVector3> aabb_min, aabb_max;  // physical obstacles, refreshed by sync()
  std::vector<Vec3> centers;                  // of the obstacles at the synced time
  // Bullet's dynamic AABB tree over the obstacles alone: the sensor's
  // candidate query then never walks through the (many) UAV proxies that
  // share the world's broadphase. Leaf data = obstacle index.
  btDbvt obstacle_tree;
  std::vector<btDbvtNode*> obstacle_leaves;

  /// Conservative culling test of the segment against the bounding circle
  /// (cylinder, in the horizontal plane) or sphere; boxes rely on their AABB.
  bool may_hit(std::size_t k, const Vec3& from, const Vec3& to) const {
    const ObstacleSpec& o = specs[k];
    if (o.shape == ShapeType::box || o.shape == ShapeType::mesh) return true;
    const bool planar = o.shape == ShapeType::cylinder;
    Vec3 d = to - from, c = centers[k] - from;
    if (planar) d.z() = c.z() = 0.0;
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp(c.dot(d) / len2, 0.0, 1.0) : 0.0;
    const double reach = o.radius + 1e-6 * (1.0 + o.radius);  // slack for the tessellation's rounding
    return (c - s * d).squaredNorm() <= reach * reach;
  }
  template <class RayOf>
  double nearest_fraction(std::span<const int> candidates, RayOf ray_of, int& struck) const;

  btSphereShape uav_shape{0.5};
  struct Pending {
    btCollisionObject* object;
    int group, mask;
  };
  std::vector<Pending> pending;  // created, not yet in the world (until the first sync)
  std::vector<std::unique_ptr<btCollisionObject>> uav_objects;
  // Only with mesh obstacles: per UAV, its body grown by the safety margin.
  std::unique_ptr<btSphereShape> margin_shape;
  std::vector<std::unique_ptr<btCollisionObject>> margin_objects;
  std::optional<double> ground;  ///< m, height of the ground plane
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btCollisionObject> ground_object;

  /// Per UAV, a sphere of `radius` (body + safety margin) tested against mesh zones.
  void add_margin_spheres(int uav_count, double radius);
  /// The ground plane at `height`; its contacts are tagged as obstacle `obstacle_count`.
  void add_ground(double height, int obstacle_count);

  ~Impl() {
    if (ground_object) world.removeCollisionObject(ground_object.get());
    for (auto& o : margin_objects) world.removeCollisionObject(o.get());
    for (auto& o : uav_objects) world.removeCollisionObject(o.get());
    for (auto& o : zone_objects) world.removeCollisionObject(o.get());
    for (auto& o : obstacle_objects) world.removeCollisionObject(o.get());
  }
};

}  // namespace starling
