#pragma once
// What a UAV knows about an obstacle: an estimate built from its own ray hits
// (or, with the oracle sensor, from ground truth in the same form). This is the
// only obstacle information a controller ever receives.

#include "starling/common/math.hpp"

namespace starling {

struct ObstacleEstimate {
  int track_id = -1;               ///< perception's own track id (the oracle: the obstacle's index)
  Vec2 center = Vec2::Zero();      ///< m, estimated horizontal centre of the cross-section
  double radius = 0.0;             ///< m, estimated cross-section radius
  Vec2 velocity = Vec2::Zero();    ///< m/s, estimated horizontal velocity (0 until two fitted readings)
  double distance = 0.0;           ///< m, horizontal distance UAV -> estimated centre (US)
  double bearing = 0.0;            ///< rad, bearing of the centre from the UAV, CCW from +x (chi)
  int hits = 0;                    ///< hits of the cluster last associated with the track (0 for the oracle)
};

}  // namespace starling
