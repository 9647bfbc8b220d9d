#pragma once
// Swarm metrics of docs/SPEC.md §6, from ground truth. Only the metrics and
// the world see ground truth; controllers never do.

#include <span>
#include <vector>

#include "starling/control/controller.hpp"
#include "starling/vehicle/fixed_wing.hpp"
#include "starling/world/collision_world.hpp"
#include "starling/world/obstacle_spec.hpp"

namespace starling {

/// Metrics of one instant.
struct Metrics {
  double t = 0.0;                       ///< s
  double order = 1.0;                   ///< Phi, eq. (26); 1 for a single UAV
  double safety = 1.0;                  ///< Phi_s = 1 - (UAVs touching an obstacle zone) / n, eq. (27)
  double tracking_error = 0.0;          ///< m, |mean q - q_L|, eq. (28)
  double altitude_error = 0.0;          ///< m, mean h - h_L (signed), eq. (29)
  double min_obstacle_clearance = 0.0;  ///< m, min over UAVs and obstacles of centre-to-surface distance (<0 inside); +inf without obstacles
  double min_uav_distance = 0.0;        ///< m, min centre distance of two UAVs; +inf if none within comm range
  int obstacle_contacts = 0;            ///< (UAV, obstacle zone) pairs in contact (Bullet)
  int uav_contacts = 0;                 ///< UAV-UAV body pairs in contact (Bullet)
  int virtual_zone_uavs = 0;            ///< UAVs closer than virtual_zone_clearance to an obstacle surface
  int evading = 0;                      ///< UAVs in the evasion pattern
  int following = 0;                    ///< UAVs in the local-following pattern
};

/// Order parameter Phi (eq. 26) of 3-D velocities, in O(n):
/// sum_{i != j} u_i . u_j = |sum u|^2 - n for unit vectors u.
double order_parameter(std::span<const Vec3> velocities);

struct MetricsInput {
  double t = 0.0;
  std::span<const UavState> uavs;
  std::span<const Mode> modes;
  Vec3 leader_position = Vec3::Zero();
  std::span<const ObstacleSpec> obstacles;
  const ContactReport* contacts = nullptr;
  double min_uav_distance = 0.0;        ///< from the shared neighbour grid
  double virtual_zone_clearance = 5.0;  ///< m
};

/// Computes the metrics of one instant; `per_obstacle_clearance` receives,
/// for each obstacle, the smallest centre-to-surface distance of any UAV.
Metrics compute_metrics(const MetricsInput& in, std::vector<double>& per_obstacle_clearance);

/// The obstacle clearances of some of the UAVs: per obstacle and overall, the
/// smallest signed centre-to-surface distance, and how many of these UAVs are
/// within the virtual-zone clearance of a surface. Minima and counts do not
/// depend on how the UAVs are split into blocks, so blocks can run in parallel.
struct ClearanceBlock {
  std::vector<double> per_obstacle;
  double min = 0.0;
  int virtual_zone_uavs = 0;
  std::vector<int> nearest_uav;  ///< per obstacle: the UAV (index into in.uavs) of per_obstacle, -1 for the seed's
  std::vector<int> relevant;     ///< scratch: the obstacles a group of nearby UAVs must test
};

/// Buffers of compute_metrics, kept by the caller so a step allocates nothing.
/// They also carry the search's seeds from one call to the next: per obstacle,
/// the UAV nearest to it last time, whose distance now is an upper bound of
/// the minimum that lets the others skip it. Seeds change only the work, never
/// a result.
struct MetricsScratch {
  std::vector<Vec3> velocities, centers, half;
  std::vector<int> seed_uav;  ///< per obstacle, an index into in.uavs; -1 (or out of range): none
  std::vector<double> seed;   ///< per obstacle, that UAV's signed distance now (+inf without one)
  ClearanceBlock all;
};
Metrics compute_metrics(const MetricsInput& in, std::vector<double>& per_obstacle_clearance, MetricsScratch& scratch);

/// compute_metrics in parts, for a caller that splits the UAVs into blocks:
/// place_obstacles once, clearances(begin, end) per block (in any order, in
/// parallel), merge_clearances into one, finish_metrics with the merged block.
void place_obstacles(const MetricsInput& in, MetricsScratch& scratch);
void clearances(const MetricsInput& in, const MetricsScratch& placed, std::size_t begin, std::size_t end,
                ClearanceBlock& out);
/// The same for the UAVs `uavs` (indices into in.uavs, in any order). Given in
/// an order that keeps nearby UAVs together (a grid's cell order), whole groups
/// skip the obstacles they are far from; the result is the same in any order.
void clearances(const MetricsInput& in, const MetricsScratch& placed, std::span<const int> uavs, ClearanceBlock& out);
void merge_clearances(ClearanceBlock& into, const ClearanceBlock& block);
/// Keeps the merged block's nearest UAVs as the seeds of the next call.
void remember_seeds(const ClearanceBlock& all, MetricsScratch& scratch);
Metrics finish_metrics(const MetricsInput& in, const ClearanceBlock& all, std::vector<double>& per_obstacle_clearance,
                       MetricsScratch& scratch);

}  // namespace starling
