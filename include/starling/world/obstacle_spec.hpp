#pragma once
// Obstacles as the scenario describes them, and their scripted motion.
// Pure functions of time: where an obstacle is at t never depends on stepping.

#include <array>
#include <memory>
#include <string_view>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/world/mesh_geometry.hpp"

namespace starling {

enum class ShapeType { cylinder, sphere, box, mesh };
inline constexpr std::array<std::string_view, 4> kShapeNames = {"cylinder", "sphere", "box", "mesh"};

enum class MotionType { fixed, constant_velocity, back_and_forth, waypoint_loop };
inline constexpr std::array<std::string_view, 4> kMotionNames = {"static", "constant_velocity", "back_and_forth",
                                                                 "waypoint_loop"};

/// Scripted kinematic path of an obstacle's reference point (its centre).
/// For cylinders the vertical component is always 0: they move horizontally.
struct MotionSpec {
  MotionType type = MotionType::fixed;
  Vec3 velocity = Vec3::Zero();     ///< m/s, constant_velocity
  Vec3 to = Vec3::Zero();           ///< back_and_forth: the far end (the near end is the start centre)
  double speed = 0.0;               ///< m/s, back_and_forth and waypoint_loop
  std::vector<Vec3> waypoints;      ///< waypoint_loop: visited after the start centre, then back to it
};

struct ObstacleSpec {
  ShapeType shape = ShapeType::cylinder;
  Vec3 center = Vec3::Zero();  ///< m; for a cylinder (x, y, middle of its z range); a mesh: its origin (`position`)
  double radius = 0.0;         ///< m, cylinder and sphere
  double z_min = 0.0;          ///< m, cylinder bottom
  double z_max = 0.0;          ///< m, cylinder top
  /// m, a cylinder's [bottom, top] when the file gives no `z`: taller than any flight.
  static constexpr double kDefaultCylinderBottom = -1000.0, kDefaultCylinderTop = 1000.0;
  Vec3 size = Vec3::Zero();    ///< m, box edge lengths (axis-aligned)
  std::shared_ptr<const MeshGeometry> mesh;  ///< mesh: the triangles about `center` (shared by copies)
  MotionSpec motion;

  /// Centre at time t (s) along the scripted path.
  Vec3 center_at(double t) const;
  /// Velocity of the centre at time t (m/s); piecewise constant.
  Vec3 velocity_at(double t) const;
  /// Signed distance from point p to the surface (negative inside), ground truth.
  double signed_distance(const Vec3& p, double t) const { return signed_distance_from(p, center_at(t)); }
  /// The same with the centre already known (e.g. computed once per step).
  double signed_distance_from(const Vec3& p, const Vec3& center) const;
  /// Radius of the horizontal cross-section seen at altitude h (0 if none);
  /// a box is described by its circumscribed circle, a mesh by the circle
  /// about its origin that contains its footprint.
  double cross_section_radius(double h, double t) const;
  /// Radius of the smallest circle about the centre that holds every
  /// cross-section (the widest one's radius, as cross_section_radius reads it).
  double footprint_radius() const;
  /// Lowest and highest heights of the obstacle with its centre at `center`.
  VerticalExtent vertical_extent_about(const Vec3& center) const;
  /// Half extents of the axis-aligned bounding box about the centre, m (a
  /// mesh's box is the smallest one centred on its origin that holds it).
  Vec3 half_extents() const;
};

}  // namespace starling
