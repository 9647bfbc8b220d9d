#pragma once
// Turns one UAV's ray readings into obstacle estimates (docs/MODEL.md §4b):
// hits grouped by object (perfect association), a circle fitted to the hits
// in the horizontal plane, and a velocity tracked across readings.

#include <span>
#include <vector>

#include "starling/sensing/obstacle_estimate.hpp"
#include "starling/sensing/range_sensor.hpp"

namespace starling {

/// Circle estimate from horizontal hit points seen from `viewpoint`:
/// algebraic (Kasa) least-squares fit with three or more well-spread hits,
/// otherwise the angular-extent formula. `ray_spacing` is the azimuth step (rad).
struct CircleEstimate {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  bool fitted = false;  ///< from the circle fit, not the angular-extent fallback
};
CircleEstimate estimate_circle(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing);

/// Per-UAV tracker state. Each UAV owns one; updating it touches nothing else.
class Perception {
 public:
  explicit Perception(const SensorConfig& config) : config_(config) {}

  /// Takes a new reading at time t from `position`; replaces the held estimates.
  void update_from_rays(double t, const Vec3& position, std::span<const RayReading> rays);
  /// Takes a reading in estimate form (the oracle sensor); velocity is given, not tracked.
  void update_from_truth(double t, std::vector<ObstacleEstimate> estimates);

  /// The held estimates, propagated to time t and re-referenced to `position`
  /// (centre moved by its velocity since the reading; distance and bearing recomputed).
  void estimates_at(double t, const Vec3& position, std::vector<ObstacleEstimate>& out) const;

 private:
  struct Track {
    ObstacleEstimate estimate;
    double time = 0.0;  ///< of the reading the estimate came from
    int fits = 0;       ///< readings whose centre came from the circle fit
    Vec2 fit_center = Vec2::Zero();  ///< centre of the latest fitted reading
    double fit_time = 0.0;           ///< and its time
  };
  SensorConfig config_;
  std::vector<Track> tracks_;  // sorted by track id
};

}  // namespace starling
