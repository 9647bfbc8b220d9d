#pragma once
// One simulation run: the scenario (model, immutable), the state, and the
// fixed step pipeline (docs/MODEL.md §2.6, STYLE "fixed, named step pipeline"):
//
//   sense -> decide -> integrate -> advance leader/obstacles -> sync Bullet
//   -> communicate (broadcasts for the next step) -> contact checks -> metrics
//
// Every UAV decides from the same snapshot; phases run in parallel over UAVs
// with each UAV writing only its own slot, so results never depend on the
// thread count.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "starling/control/controller.hpp"
#include "starling/leader/virtual_leader.hpp"
#include "starling/metrics/metrics.hpp"
#include "starling/scenario/scenario.hpp"
#include "starling/sensing/perception.hpp"
#include "starling/sensing/range_sensor.hpp"
#include "starling/sensing/reading_delay.hpp"
#include "starling/sim/neighbour_grid.hpp"
#include "starling/vehicle/fixed_wing.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

/// Totals of the range sensors and trackers over the run (summary.json, "perception").
struct PerceptionTotals {
  std::int64_t readings = 0;          ///< scans delivered to perception
  std::int64_t returns = 0;           ///< rays that returned a range
  std::int64_t dropped_returns = 0;   ///< rays that struck a surface but were lost to dropout
  std::int64_t tracks_confirmed = 0;  ///< tracks reported after M of N
  std::int64_t tracks_dropped = 0;    ///< reported tracks deleted (K misses, out of range or memory)
};

/// Counts of limit activations over the run (diagnostics in summary.json).
struct LimitCounts {
  std::int64_t turn_rate = 0;
  std::int64_t speed = 0;
  std::int64_t climb = 0;
};

class Simulation {
 public:
  /// Builds the world and draws the initial state. `threads` <= 0 means all cores.
  explicit Simulation(const Scenario& scenario, int threads = 1);
  ~Simulation();

  /// Advances one step of dt. Throws SimulationFault if a state or command
  /// becomes non-finite; the state is then left at the last good step.
  void step();

  const Scenario& scenario() const { return scenario_; }
  std::int64_t step_index() const { return step_; }
  /// Simulated time, step * dt (never accumulated).
  double time() const { return static_cast<double>(step_) * scenario_.dt; }
  std::span<const UavState> uavs() const { return uavs_; }
  std::span<const Mode> modes() const { return modes_; }
  const LeaderReference& leader() const { return leader_.reference(); }
  /// Metrics of the current state; per-obstacle minimum clearances beside them.
  const Metrics& metrics() const { return metrics_; }
  std::span<const double> obstacle_clearances() const { return obstacle_clearance_; }
  /// Per UAV: 1 if Bullet found its body touching an obstacle's safety zone now.
  std::span<const std::uint8_t> in_zone() const { return contacts_.in_zone; }
  const LimitCounts& limit_counts() const { return limits_; }
  /// Summed over UAVs in id order.
  PerceptionTotals perception_totals() const;

  /// Keeps the last scan of one UAV (for the renderer's overlay).
  void watch_rays(int uav) { watched_uav_ = uav; }
  const SensorReading& watched_reading() const { return watched_reading_; }
  const RayFan& ray_fan() const { return sensor_.fan(); }
  /// The obstacle estimates UAV i decided with at the last step.
  std::span<const ObstacleEstimate> estimates(int uav) const;

 private:
  bool sensor_due(std::int64_t k) const;
  void sense();
  void communicate();
  void decide_and_integrate();
  void evaluate();

  Scenario scenario_;
  std::int64_t step_ = 0;
  std::vector<UavState> uavs_;
  std::vector<Mode> modes_;
  VirtualLeader leader_;
  CollisionWorld world_;
  RangeSensor sensor_;
  std::vector<Perception> perception_;
  std::vector<ReadingDelay> delays_;   ///< per UAV, only with sensor latency
  std::vector<PerceptionTotals> sensed_;  ///< per UAV: readings, returns, dropped (tracker counts live in perception_)
  std::unique_ptr<Controller> controller_;
  NeighbourGrid grid_;

  // Per-UAV buffers of the current step (each written only by its UAV's task).
  std::vector<Vec3> positions_;
  std::vector<std::vector<ObstacleEstimate>> estimates_;
  // The radio: one broadcast per UAV, and per receiver the ids it heard
  // (ascending). Receivers index the shared table instead of holding copies:
  // in a dense 10,000-UAV flock the copies took ~800 MB.
  std::vector<NeighbourBroadcast> broadcasts_;
  std::vector<std::vector<int>> heard_;
  std::vector<UavState> next_;
  std::vector<Mode> next_modes_;
  std::vector<LimitHits> hits_;
  std::vector<double> nearest_;  ///< m, distance to the nearest neighbour within radio range (+inf if none)

  ContactReport contacts_;
  Metrics metrics_;
  std::vector<double> obstacle_clearance_;
  LimitCounts limits_;
  int watched_uav_ = -1;
  SensorReading watched_reading_;

  struct Parallel;
  std::unique_ptr<Parallel> parallel_;
};

}  // namespace starling
