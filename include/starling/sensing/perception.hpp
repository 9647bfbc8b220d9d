#pragma once
// One UAV's perception (docs/MODEL.md, Sensing): from the ranges of a scan
// alone, segmentation into clusters, a circle per cluster, and tracks with
// ids of perception's own making. No object identity reaches it.

#include <optional>
#include <span>
#include <vector>

#include "starling/sensing/obstacle_estimate.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "starling/sensing/segmentation.hpp"
#include "starling/sensing/tracker.hpp"
#include "starling/sensing/vertical_extent.hpp"

namespace starling {

/// Per-thread work space of Perception::update (no allocation per step once warm).
struct PerceptionScratch {
  std::vector<Vec3> points;
  std::vector<int> labels;
  std::vector<ClusterMeasurement> clusters;
  std::vector<double> best_tilt;
  std::vector<std::uint8_t> sides;  ///< per cluster, where its hits' rays point: kBelow | kLevel | kAbove
  std::vector<std::size_t> offsets, fill;  ///< cluster c's points: [offsets[c], offsets[c + 1])
  std::vector<Vec2> cluster_points;
  std::vector<int> merged_into;
  OverhangScratch overhang;  ///< split_overhangs'
  std::vector<Vec2> merged_points;
  std::vector<ClusterMeasurement> measurements;  ///< what the tracker gets (chains of walls expanded)
  std::vector<double> ranges;                    ///< the reading without its ground returns
  std::vector<std::size_t> vertices;             ///< a wall chain's polyline vertices
  std::vector<VerticalExtent> extents;           ///< per cluster, its heights

  /// Room for a reading of `rays` (no cluster has more rays, nor a scan more clusters).
  void reserve(std::size_t rays) {
    points.reserve(rays);
    labels.reserve(rays);
    clusters.reserve(rays);
    best_tilt.reserve(rays);
    sides.reserve(rays);
    offsets.reserve(rays + 1);
    fill.reserve(rays);
    cluster_points.reserve(rays);
    merged_into.reserve(rays);
    overhang.reserve(rays);
    merged_points.reserve(rays);
    measurements.reserve(rays);
    ranges.reserve(rays);
    vertices.reserve(rays);
    extents.reserve(rays);
  }
};

class Perception {
 public:
  /// `ground_height`: the known height of the ground plane (none: no ground);
  /// returns there are ground, not obstacles.
  explicit Perception(const SensorConfig& config, std::optional<double> ground_height = std::nullopt);

  /// Takes a reading of the ray fan `fan` (the range sensor's).
  void update(const RayFan& fan, const SensorReading& reading, PerceptionScratch& scratch);
  /// Takes a reading in estimate form (the oracle sensor); velocity is given, not tracked.
  void update_from_truth(double t, std::span<const ObstacleEstimate> estimates);

  /// The reported estimates, propagated to time t and re-referenced to
  /// `position` (centre moved by its velocity; distance and bearing recomputed).
  void estimates_at(double t, const Vec3& position, std::vector<ObstacleEstimate>& out) const;

  const TrackerCounts& counts() const { return tracker_.counts(); }
  /// Calls v(name, field) for what changes between updates (the simulation's
  /// State hash); the configuration is left out.
  template <class V>
  void visit_state(V&& v) const {
    tracker_.visit_state(v);
    v("oracle", oracle_);
    v("truth_time", truth_time_);
    v("truth", truth_);
  }
  /// Room for this many estimates and tracks, so updates do not allocate.
  void reserve(std::size_t obstacles) {
    truth_.reserve(obstacles);
    tracker_.reserve(obstacles);
  }

 private:
  SensorConfig config_;
  std::optional<double> ground_height_;
  SegmentationParams segmentation_;
  double fit_tolerance_;
  Tracker tracker_;
  bool oracle_ = false;
  double truth_time_ = 0.0;
  std::vector<ObstacleEstimate> truth_;
};

}  // namespace starling
