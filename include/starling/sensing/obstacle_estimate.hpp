#pragma once
// What a UAV knows about an obstacle: an estimate built from its own ray hits
// (or, with the oracle sensor, from ground truth in the same form). This is the
// only obstacle information a controller ever receives.

#include <algorithm>
#include <limits>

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
  /// m, the heights between which the obstacle may lie: the estimate is a
  /// vertical prism on the circle, open (infinite) where nothing bounds it.
  /// The paper reads every estimate as a tall cylinder (A13); controllers
  /// that do not look at these still do.
  double bottom = -std::numeric_limits<double>::infinity();
  double top = std::numeric_limits<double>::infinity();

  /// Whether the prism, grown by `clearance` above and below, spans altitude h.
  bool spans_altitude(double h, double clearance) const { return h >= bottom - clearance && h <= top + clearance; }
  /// m, how far altitude h lies above the top or below the bottom (<= 0 within).
  double vertical_gap(double h) const { return std::max(bottom - h, h - top); }
};

}  // namespace starling
