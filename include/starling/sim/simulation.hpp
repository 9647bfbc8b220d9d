#pragma once
// One simulation run: the scenario (model, immutable), the state, and the
// fixed step pipeline (docs/SPEC.md §2.6):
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
#include "starling/sim/radio.hpp"
#include "starling/vehicle/gnss.hpp"
#include "starling/vehicle/wind.hpp"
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

/// UAV faults applied so far (summary.json, "faults").
struct FaultTotals {
  int applied = 0;  ///< fault entries whose time has come
  int radio = 0;
  int sensor = 0;
  int stop = 0;     ///< UAVs that left the flight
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

  /// Runs the coming step's sensing now (step() then skips it), so that
  /// decision_input() shows what each UAV will decide from before it decides:
  /// how an external controller (control/external.hpp) gets its inputs. The
  /// results are the same as without it.
  void sense_ahead();
  /// What UAV i decides from at the coming step, after sense_ahead(); its
  /// neighbours go into `inbox`, which the result points into.
  DecisionInput decision_input(int uav, std::vector<NeighbourBroadcast>& inbox) const;
  /// The controller the scenario named (e.g. to hand an ExternalController its commands).
  Controller& controller() { return *controller_; }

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
  RadioTotals radio_totals() const;
  const FaultTotals& fault_totals() const { return faults_applied_; }
  /// Per UAV: 0 once a `stop` fault took it out of the flight (it is then
  /// frozen in uavs(), out of the world, the radio and the metrics).
  std::span<const std::uint8_t> flying() const { return flying_; }
  /// What UAV i believes its position is (the truth without GNSS error).
  const Vec3& believed_position(int uav) const { return believed_q_[static_cast<std::size_t>(uav)]; }
  /// The wind UAV i feels now (m/s, ground = air + wind).
  Vec3 wind(int uav) const { return wind_model_.wind(gust_[static_cast<std::size_t>(uav)]); }

  /// Keeps the last scan of one UAV (for the renderer's overlay).
  void watch_rays(int uav) { watched_uav_ = uav; }
  const SensorReading& watched_reading() const { return watched_reading_; }
  /// Keeps every UAV's last scan from now on (reading()); off by default, it costs a copy per scan.
  void keep_readings() { readings_.resize(uavs_.size()); }
  /// UAV i's last scan since keep_readings(); empty ranges before the first (and with the oracle sensor).
  const SensorReading& reading(int uav) const { return readings_[static_cast<std::size_t>(uav)]; }
  const RayFan& ray_fan() const { return sensor_.fan(); }
  /// The obstacle estimates UAV i decided with at the last step.
  std::span<const ObstacleEstimate> estimates(int uav) const;

 private:
  bool sensor_due(std::int64_t k) const;
  void apply_faults();
  void believe(std::size_t i, std::uint64_t step);
  void update_positions();
  void sense();
  void communicate();
  void gather_input(std::size_t i, std::vector<NeighbourBroadcast>& inbox, DecisionInput& in) const;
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
  // in a dense 10,000-UAV flock the copies took ~800 MB. With a delay the
  // tables of the last delay_steps rounds are kept (a ring); only the
  // imperfect radio copies states, into its receivers' memories (Radio).
  struct RadioRound {
    std::int64_t step = -1;
    bool sent = false;
    std::vector<NeighbourBroadcast> broadcasts;
    std::vector<std::vector<int>> heard;
  };
  std::vector<RadioRound> rounds_;
  Radio radio_;
  std::vector<RadioTotals> radio_counts_;  ///< per receiver (broadcasts: per sender)
  RadioRound& round_at(std::int64_t k) { return rounds_[static_cast<std::size_t>(k) % rounds_.size()]; }

  // Flight conditions: own-state estimate, wind, faults (docs/MODEL.md).
  GnssModel gnss_model_;
  WindModel wind_model_;
  std::vector<GnssError> gnss_error_;  ///< m, per UAV, the current position error
  std::vector<Vec3> gust_;        ///< m/s, per UAV, the current gust
  std::vector<Vec3> believed_q_;  ///< m, per UAV, navigation solution: position
  std::vector<Vec3> believed_p_;  ///< m/s, per UAV, navigation solution: ground velocity
  std::vector<FaultSpec> faults_;  ///< by time, then file order
  std::size_t next_fault_ = 0;
  FaultTotals faults_applied_;
  std::vector<std::uint8_t> flying_, radio_ok_, sensor_ok_;
  bool any_stopped_ = false;
  bool any_radio_fault_ = false;
  std::vector<UavState> flying_uavs_;  ///< metrics input once a UAV stopped
  std::vector<Mode> flying_modes_;
  std::vector<UavState> next_;
  std::vector<Mode> next_modes_;
  std::vector<LimitHits> hits_;
  std::vector<double> nearest_;  ///< m, distance to the nearest neighbour within radio range (+inf if none)

  ContactReport contacts_;
  Metrics metrics_;
  MetricsScratch metrics_scratch_;
  std::vector<std::uint8_t> bad_command_;  ///< per UAV, this step: its command was not finite
  std::vector<double> obstacle_clearance_;
  LimitCounts limits_;
  int watched_uav_ = -1;
  SensorReading watched_reading_;
  std::vector<SensorReading> readings_;  ///< per UAV after keep_readings(), else empty
  std::int64_t sensed_step_ = -1;        ///< the step whose sensing is done (sense_ahead)

  struct Parallel;
  std::unique_ptr<Parallel> parallel_;
};

}  // namespace starling
