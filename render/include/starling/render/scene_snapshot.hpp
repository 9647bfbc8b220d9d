#pragma once
// What one frame shows, as plain data: the renderer draws only from this, so a
// frame can come from a live Simulation (snapshot_from_simulation.hpp) or from
// a recorded run directory (recorded_run.hpp) alike. World frame of
// docs/MODEL.md: x, y horizontal, h (= z) up, metres; headings CCW from +x.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/control/controller.hpp"
#include "starling/world/obstacle_spec.hpp"

namespace starling::render {

/// One obstacle where it is at the snapshot's time.
struct ObstacleView {
  ShapeType shape = ShapeType::cylinder;
  Vec3 center = Vec3::Zero();  ///< m; cylinders use only x, y (their height is z_min..z_max)
  double radius = 0.0;         ///< m, cylinder and sphere
  double z_min = 0.0;          ///< m, cylinder bottom
  double z_max = 0.0;          ///< m, cylinder top
  Vec3 size = Vec3::Zero();    ///< m, box edge lengths (axis-aligned)
  bool moving = false;         ///< scripted motion (drawn in the threat colour)
  std::shared_ptr<const MeshGeometry> mesh;  ///< mesh: triangles about `center`
};

/// Axis-aligned bounds of the obstacle as drawn, m.
void obstacle_bounds(const ObstacleView& o, Vec3& lo, Vec3& hi);

/// One UAV: the recorded kinematic state and the pattern in force.
struct UavView {
  Vec3 position = Vec3::Zero();  ///< m
  double psi = 0.0;              ///< rad, heading CCW from +x
  double V = 0.0;                ///< m/s, horizontal airspeed
  double hdot = 0.0;             ///< m/s, climb rate; flight-path angle = atan2(hdot, V)
  Mode mode = Mode::collective;
};

/// One ray of the watched UAV's fan, as a world-frame segment from that UAV.
struct RayView {
  Vec3 end = Vec3::Zero();  ///< m: the hit point, or the end of an unobstructed ray
  bool hit = false;
};

struct SceneSnapshot {
  double t = 0.0;               ///< s, simulated time
  std::string scenario;         ///< scenario name (overlay)
  std::string controller;       ///< controller type (overlay)
  double order = 1.0;           ///< order parameter Phi (overlay)
  double safety = 1.0;          ///< safety Phi_s (overlay)
  std::vector<ObstacleView> obstacles;
  std::optional<double> ground;  ///< m, height of the scenario's ground plane (none: the grid at 0 is only a reference)
  std::vector<UavView> uavs;    ///< by id
  /// Per UAV (same index as uavs), past positions oldest first; may be empty.
  std::vector<std::vector<Vec3>> trails;
  std::optional<Vec3> leader;   ///< m, virtual leader position
  int watched_uav = -1;         ///< index into uavs whose ray fan is drawn, -1 for none
  std::vector<RayView> rays;    ///< the watched UAV's fan (from its current position)
};

}  // namespace starling::render
