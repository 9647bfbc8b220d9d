#pragma once
// Range sensor and perception configuration (docs/MODEL.md, Sensing;
// docs/SCENARIOS.md, `sensor`). Imperfections are off by default.

#include <array>
#include <limits>
#include <string_view>

#include "starling/config/param_visitor.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

enum class SensorType { raycast, oracle };
inline constexpr std::array<std::string_view, 2> kSensorTypeNames = {"raycast", "oracle"};

/// Which unfitted clusters wider than an extent circle become a chain
/// of small circles (docs/MODEL.md, Sensing, "Walls and buildings"): those
/// whose hits lie on a polyline (`flat`: flat faces only; docs/ROBUSTNESS.md's
/// sweeps), or every one whose hits span a wall's length (`any`, the default:
/// also the arcs of round obstacles merged into one cluster, and the notch
/// between them).
enum class ChainShapes { flat, any };
inline constexpr std::array<std::string_view, 2> kChainShapesNames = {"flat", "any"};

struct SensorConfig {
  SensorType type = SensorType::raycast;
  double range = 15.0;               ///< m, ray length (R)
  int azimuth_rays = 36;             ///< angular resolution: 360 / azimuth_rays deg between columns
  int elevation_rays = 5;            ///< rings, evenly over [-spread/2, +spread/2]
  double elevation_spread_deg = 60;  ///< deg, total elevation spread of the fan
  double fov_deg = 360;              ///< deg, azimuth field of view centred on the heading
  double rate_hz = 40.0;             ///< Hz, reading rate; a reading is held between updates
  double mesh_tolerance = kDefaultRayMeshTolerance;  ///< m, chord error of the tessellated surfaces rays hit; 0: exact convex shapes

  // Imperfections of a real range sensor.
  double range_noise = 0.0;  ///< m, standard deviation of an additive Gaussian range error
  double dropout = 0.0;      ///< probability that a ray returns nothing
  double latency = 0.0;      ///< s, a reading reaches perception this much after it was taken

  // Perception: segmentation and tracking (docs/MODEL.md, Sensing).
  double cluster_gap = 0.5;             ///< m, fixed part of the gap that separates clusters
  double cluster_incidence_deg = 45;    ///< deg, shallowest surface incidence kept in one cluster (adaptive part)
  bool split_overhangs = true;          ///< a cluster's hits nearer than its level cross-section become an obstacle of their own
  int fit_min_hits = 3;                 ///< fewest hits of a cluster's level ring fitted with a circle (else an extent circle)
  int confirm_hits = 2;                 ///< M: a track is reported after hits in M ...
  int confirm_window = 3;               ///< ... of the last N readings
  int delete_misses = 3;                ///< K: a reported track is dropped after K misses in view
  double track_accel_noise = 3.0;       ///< m/s^2, process noise of the constant-velocity Kalman filter
  double track_memory = 2.0;            ///< s, a track out of the field of view is kept this long
  bool track_fit_covariance = true;     ///< a fitted centre is weighed by the fit's own covariance under the range noise (false: a fixed sigma)
  double track_fit_hit_sigma = 0.0;     ///< m, with track_fit_covariance: the per-hit error that covariance assumes at least (a fit's model error)
  double track_manoeuvre_sigma = 4.0;   ///< a measurement this many sigma off the prediction restarts the filter there (0: never)
  ChainShapes chains = ChainShapes::any;  ///< which wide unfitted clusters become chains of small circles

  void visit(ParamVisitor& v) {
    v.choice("type", type, kSensorTypeNames, "raycast (Bullet ray fan) or oracle (ground truth, for comparison)");
    v.number("range", range, Bound::positive(), "m, ray length");
    v.integer("azimuth_rays", azimuth_rays, Bound::between(1, 3600), "rays per 360 deg");
    v.integer("elevation_rays", elevation_rays, Bound::between(1, 181), "rings");
    v.number("elevation_spread_deg", elevation_spread_deg, Bound::between(0, 180), "deg, total spread");
    v.number("fov_deg", fov_deg, Bound{0.0, 360.0, true, false}, "deg, azimuth field of view");
    v.number("rate_hz", rate_hz, Bound::positive(), "Hz, reading rate");
    v.number("mesh_tolerance", mesh_tolerance, Bound::between(0.0, 1.0), "m, ray-target tessellation error; 0 = exact");
    v.number("range_noise", range_noise, Bound::non_negative(), "m, range error standard deviation");
    v.number("dropout", dropout, Bound::between(0.0, 1.0), "probability that a ray returns nothing");
    v.number("latency", latency, Bound::between(0.0, 10.0), "s, reading latency");
    v.number("cluster_gap", cluster_gap, Bound::non_negative(), "m, fixed part of the segmentation gap");
    v.number("cluster_incidence_deg", cluster_incidence_deg, Bound{0.0, 90.0, true, false},
             "deg, shallowest incidence kept in one cluster");
    v.flag("split_overhangs", split_overhangs,
           "a cluster's hits that lie nearer the sensor than its cross-section nearest level, in their column, "
           "become an obstacle of their own (an overhang, a box above a wall's edge), not part of that cross-section");
    v.integer("fit_min_hits", fit_min_hits, Bound::between(3, 3600),
              "fewest hits of a cluster for a circle fit (three always lie on a circle; a fourth tests roundness)");
    v.integer("confirm_hits", confirm_hits, Bound::between(1, 32), "M of the M-of-N track confirmation");
    v.integer("confirm_window", confirm_window, Bound::between(1, 32), "N of the M-of-N track confirmation");
    v.integer("delete_misses", delete_misses, Bound::between(1, 1000), "K, misses before a track is dropped");
    v.number("track_accel_noise", track_accel_noise, Bound::positive(), "m/s^2, tracker process noise");
    v.number("track_memory", track_memory, Bound::non_negative(), "s, how long a track out of view is kept");
    v.flag("track_fit_covariance", track_fit_covariance,
           "the tracker weighs a fitted centre by the fit's own covariance under the range noise, not by a fixed sigma");
    v.number("track_fit_hit_sigma", track_fit_hit_sigma, Bound::between(0.0, 1.0),
             "m, with track_fit_covariance: the per-hit error the fit's covariance assumes at least, for the part of a "
             "fit's error the range noise does not explain (an obstacle that is not round); 0 = the range noise alone");
    v.number("track_manoeuvre_sigma", track_manoeuvre_sigma, Bound::non_negative(),
             "Mahalanobis distance of a measurement from the prediction beyond which the obstacle is taken to have "
             "manoeuvred and the filter restarts at the measurement; 0 = never");
    v.choice("chains", chains, kChainShapesNames,
             "any (default) or flat (only clusters on a polyline): which wide unfitted clusters become chains of small circles");
  }
};

}  // namespace starling
