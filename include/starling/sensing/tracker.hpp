#pragma once
// Multi-obstacle tracker of one UAV (docs/MODEL.md, Sensing): clusters of a
// scan, as circles, are associated with tracks by gated nearest neighbour on
// the tracks' predicted centres; a track is reported after hits in M of the
// last N readings and dropped after K misses while in view. Centre and
// velocity come from a constant-velocity Kalman filter fed by fitted circles
// only; track ids are perception's own.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "starling/sensing/circle_estimate.hpp"
#include "starling/sensing/obstacle_estimate.hpp"
#include "starling/sensing/sensor_config.hpp"

namespace starling {

/// One cluster of a scan, as the tracker receives it.
struct ClusterMeasurement {
  CircleEstimate circle;
  int hits = 0;
  /// A wall chain's link: the unit normal of the face it lies on (toward the
  /// sensor), along which the face's motion is seen; zero for other clusters.
  Vec2 face_normal = Vec2::Zero();
  /// m, the heights between which the obstacle may lie (open: infinite).
  double bottom = -std::numeric_limits<double>::infinity();
  double top = std::numeric_limits<double>::infinity();
};

/// Running totals of one tracker, for the run summary.
struct TrackerCounts {
  std::int64_t confirmed = 0;  ///< tracks that reached M of N
  std::int64_t dropped = 0;    ///< reported tracks that were deleted
  std::int64_t manoeuvres = 0; ///< filter restarts on a measurement beyond manoeuvre_sigma
};

/// Where a reading was taken from and what it could see.
struct SensorView {
  double time = 0.0;           ///< s
  Vec2 origin = Vec2::Zero();  ///< m, horizontal position of the sensor
  double heading = 0.0;        ///< rad
  double range = 0.0;          ///< m
  double half_fov = kPi;       ///< rad; pi = all round
  /// Some part of the circle lies within range and the field of view: a
  /// track there should have been seen, so not seeing it is a miss.
  bool sees(const Vec2& center, double radius) const;
  /// The circle's nearest point lies within range.
  bool reaches(const Vec2& center, double radius) const;
};

struct TrackerParams {
  int confirm_hits = 2, confirm_window = 3, delete_misses = 3;
  double accel_noise = 3.0;   ///< m/s^2
  double fit_sigma = 0.05;    ///< m, standard deviation of a fitted centre (and, + 0.1 m, of a face's offset)
  /// With `sensor.track_fit_covariance`: m^2, the per-hit variance (the range
  /// noise's, or track_fit_hit_sigma^2 if larger) by which a fitted circle's
  /// centre_spread is scaled and added to fit_floor^2 to give the centre's
  /// covariance instead (zero: fit_sigma).
  double fit_range_variance = 0.0;
  double fit_floor = 0.05;    ///< m, what the range noise does not explain: the tessellation, the fit's bias
  double memory = 2.0;        ///< s
  /// A measurement whose Mahalanobis distance from the predicted one exceeds
  /// this restarts the filter at it, the velocity kept as a loose prior (0: never).
  double manoeuvre_sigma = 4.0;
  static TrackerParams from(const SensorConfig& c);
};

/// Associated readings whose vertical extents a track unites.
inline constexpr std::size_t kExtentReadings = 3;

class Tracker {
 public:
  explicit Tracker(const TrackerParams& params) : params_(params) {}

  /// Predicts every track to the reading's time, associates the clusters,
  /// updates, confirms, drops and creates tracks.
  void update(const SensorView& view, std::span<const ClusterMeasurement> clusters);

  /// Reported (confirmed) tracks, propagated to time t; distance and bearing
  /// are left to the caller.
  void reported_at(double t, std::vector<ObstacleEstimate>& out) const;

  const TrackerCounts& counts() const { return counts_; }
  /// Whether absorbing a fitted circle reads its center_spread (only then
  /// need the fit compute it).
  bool reads_fit_spread() const { return params_.fit_range_variance > 0.0; }
  std::size_t track_count() const { return tracks_.size(); }
  /// Calls v(name, field) for what changes between updates (the simulation's
  /// State hash); parameters and the scratch of one update are left out.
  template <class V>
  void visit_state(V&& v) const {
    v("next_id", next_id_);
    v("confirmed", counts_.confirmed);
    v("dropped", counts_.dropped);
    v("manoeuvres", counts_.manoeuvres);
    v("tracks", tracks_.size());
    for (const Track& t : tracks_) {
      v("id", t.id), v("time", t.time), v("x", t.x), v("P", t.P), v("filtered", t.filtered);
      v("shape_from_fit", t.shape_from_fit), v("center", t.center), v("radius", t.radius);
      v("fitted_radius", t.fitted_radius), v("fits", t.fits), v("hits", t.hits), v("history", t.history);
      v("readings", t.readings), v("misses", t.misses), v("confirmed", t.confirmed), v("last_seen", t.last_seen);
      v("face", t.face), v("face_normal", t.face_normal), v("f", t.f), v("Pf", t.Pf);
      for (const VerticalExtent& x : t.extents) v("bottom", x.bottom), v("top", x.top);
    }
  }
  /// Room for this many tracks (and their association scratch).
  void reserve(std::size_t tracks) {
    tracks_.reserve(tracks);
    assigned_track_.reserve(tracks);
    assigned_cluster_.reserve(tracks);
    pairs_.reserve(tracks);
  }

 private:
  struct Track {
    int id = 0;
    double time = 0.0;              ///< s, of the reading the track was last brought to
    Eigen::Vector4d x = Eigen::Vector4d::Zero();  ///< Kalman state: centre x, y; velocity x, y
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    bool filtered = false;          ///< the filter has been started by a fitted circle
    bool shape_from_fit = false;    ///< the reported circle is the filter's (else the last extent circle)
    Vec2 center = Vec2::Zero();     ///< reported centre at `time`
    double radius = 0.0;            ///< reported radius
    double fitted_radius = 0.0;     ///< mean radius of the fitted circles
    int fits = 0;
    int hits = 0;                   ///< hits of the last associated cluster
    std::uint32_t history = 0;      ///< bit k: associated k readings ago
    int readings = 0;               ///< readings since the track was created
    int misses = 0;                 ///< consecutive misses in view
    bool confirmed = false;
    double last_seen = 0.0;
    /// m, the vertical extents of the last kExtentReadings associated clusters,
    /// newest first; the track reports their union, so one reading whose ray
    /// above a hit dropped out does not make a column look short.
    std::array<VerticalExtent, kExtentReadings> extents{};
    VerticalExtent extent() const;
    // A face's motion along its normal, from wall-chain links (fitted circles
    // take precedence): offset along face_normal and its rate, and covariance.
    bool face = false;
    Vec2 face_normal = Vec2::Zero();
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    Eigen::Matrix2d Pf = Eigen::Matrix2d::Zero();
    Vec2 velocity() const {
      if (filtered) return x.tail<2>();
      return face ? Vec2(f(1) * face_normal) : Vec2::Zero();
    }
  };

  void predict(Track& track, double t) const;
  void absorb(Track& track, const ClusterMeasurement& m, double t);
  void absorb_face(Track& track, const ClusterMeasurement& m);
  /// Whether an innovation this far from the prediction is a manoeuvre (and counts it).
  bool manoeuvred(double squared_mahalanobis);
  bool expired(const Track& track, const SensorView& view) const;

  TrackerParams params_;
  std::vector<Track> tracks_;  ///< ascending id
  int next_id_ = 0;
  TrackerCounts counts_;
  // Scratch of one update (kept to avoid allocating in a step).
  struct Pair {
    double cost;
    int track, cluster;
  };
  std::vector<Pair> pairs_;
  std::vector<int> assigned_track_, assigned_cluster_;
};

}  // namespace starling
