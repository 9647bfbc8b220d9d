#pragma once
// Range sensor configuration (docs/MODEL.md §4b).

#include <array>
#include <string_view>

#include "starling/config/param_visitor.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

enum class SensorType { raycast, oracle };
inline constexpr std::array<std::string_view, 2> kSensorTypeNames = {"raycast", "oracle"};

struct SensorConfig {
  SensorType type = SensorType::raycast;
  double range = 15.0;               ///< m, ray length (R)
  int azimuth_rays = 36;             ///< rays per elevation ring, evenly over 360 deg
  int elevation_rays = 5;            ///< rings, evenly over [-spread/2, +spread/2]
  double elevation_spread_deg = 60;  ///< deg, total elevation spread of the fan
  double rate_hz = 40.0;             ///< Hz, reading rate; a reading is held between updates
  double velocity_smoothing_s = 0.2; ///< s, time constant of the obstacle-velocity filter
  double mesh_tolerance = kDefaultRayMeshTolerance;  ///< m, chord error of the tessellated surfaces rays hit; 0: exact convex shapes

  void visit(ParamVisitor& v) {
    v.choice("type", type, kSensorTypeNames, "raycast (Bullet ray fan) or oracle (ground truth, for comparison)");
    v.number("range", range, Bound::positive(), "m, ray length");
    v.integer("azimuth_rays", azimuth_rays, Bound::between(1, 3600), "rays per ring");
    v.integer("elevation_rays", elevation_rays, Bound::between(1, 181), "rings");
    v.number("elevation_spread_deg", elevation_spread_deg, Bound::between(0, 180), "deg, total spread");
    v.number("rate_hz", rate_hz, Bound::positive(), "Hz, reading rate");
    v.number("velocity_smoothing_s", velocity_smoothing_s, Bound::non_negative(), "s, velocity filter time constant");
    v.number("mesh_tolerance", mesh_tolerance, Bound::between(0.0, 1.0), "m, ray-target tessellation error; 0 = exact");
  }
};

}  // namespace starling
