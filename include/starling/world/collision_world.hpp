#pragma once
// The Bullet collision world (docs/SPEC.md Decision 8): every obstacle and
// every UAV body lives in one btCollisionWorld with a DBVT broadphase. This is
// the only interface to Bullet; no other module includes Bullet headers.
//
// Objects per obstacle: the physical surface (target of range-sensor rays) and
// its safety zone (the exact convex shape inflated by the scenario's
// safety_margin), which UAV bodies are contact-tested against. UAV bodies are
// spheres. Ray targets are BVH triangle meshes of the surface with chord error
// below `ray_mesh_tolerance` (m), or the exact convex shapes when it is 0.
// A mesh obstacle (OBJ) is its exact triangles in one BVH, for rays and for
// its zone, which is tested against the UAV body grown by the margin. The
// optional ground is a plane: rays hit it analytically (cast_ground) and a
// UAV body touching it is an obstacle contact (its zone has no margin).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/world/obstacle_spec.hpp"

namespace starling {

/// RayHit::obstacle of a ray that struck the ground.
inline constexpr int kGroundHit = -2;

struct RayHit {
  bool hit = false;
  double distance = 0.0;         ///< m from the ray origin
  Vec3 point = Vec3::Zero();     ///< m, world frame
  int obstacle = -1;             ///< index into the scenario's obstacle list; kGroundHit: the ground
};

/// Contacts found by Bullet's narrowphase in one step.
struct ContactReport {
  int obstacle_pairs = 0;            ///< (UAV, obstacle zone or ground) pairs in penetration
  int uav_pairs = 0;                 ///< UAV-UAV body pairs in penetration
  std::vector<std::uint8_t> in_zone; ///< per UAV: 1 if its body touches any obstacle zone
};

/// m, default chord error of the ray-target tessellation.
inline constexpr double kDefaultRayMeshTolerance = 2e-4;

struct HorizontalBound {
  Vec2 center = Vec2::Zero();  ///< m
  double radius = 0.0;         ///< m
};

class CollisionWorld {
 public:
  CollisionWorld(const std::vector<ObstacleSpec>& obstacles, int uav_count, double body_radius,
                 double safety_margin, double ray_mesh_tolerance = kDefaultRayMeshTolerance,
                 std::optional<double> ground_height = std::nullopt);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Places every obstacle where its scripted path puts it at time t (s),
  /// syncs the UAV bodies from the kinematic state, and refreshes the broadphase.
  void sync(double t, std::span<const Vec3> uav_positions);

  /// Obstacles whose bounding box intersects the cube of half-size `radius`
  /// around p (broadphase query), sorted by index. Thread-safe (read-only).
  void obstacles_near(const Vec3& p, double radius, std::vector<int>& out) const;

  /// A circle in the horizontal plane that contains obstacle k's footprint at
  /// the synced time (cylinder and sphere: their radius; box: the
  /// half-diagonal). For culling rays by azimuth.
  HorizontalBound horizontal_bound(int k) const;

  /// Nearest hit of the segment from -> to against the given obstacles only
  /// (Bullet's rayTestSingle per candidate). Thread-safe (read-only).
  RayHit cast_ray(const Vec3& from, const Vec3& to, std::span<const int> candidates) const;

  /// Height of the ground plane, m; none without ground.
  std::optional<double> ground_height() const;
  /// Where the segment from -> to (going down) meets the ground plane;
  /// obstacle = kGroundHit. No hit without ground or when it ends above it.
  RayHit cast_ground(const Vec3& from, const Vec3& to) const;

  /// Whether obstacle k is a vertical prism (cylinder, box): its side is
  /// vertical everywhere, so where a ray meets the side depends only on the
  /// ray's horizontal path, as long as the ray is between bottom and top there.
  bool is_vertical_prism(int k) const;
  /// Bottom and top of obstacle k at the synced time, m.
  VerticalExtent vertical_extent(int k) const;

  /// The first side of the given vertical prisms that the horizontal ray from
  /// `from` along the unit direction `dir` crosses within `reach` (m), however
  /// high or low the prisms are: each is cast (by Bullet, as cast_ray) at its
  /// own mid-height. `distance` is horizontal; `point` is not set. The range
  /// sensor casts one such ray per fan column instead of one per ring.
  RayHit cast_footprint(const Vec2& from, const Vec2& dir, double reach, std::span<const int> prisms) const;

  /// Number of obstacles (not counting UAV bodies).
  int obstacle_count() const;

  /// Runs the broadphase and narrowphase and counts penetrating contacts.
  ContactReport check_contacts();
  /// The same into `out`, reusing its buffer.
  void check_contacts(ContactReport& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling
