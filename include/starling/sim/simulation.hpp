#pragma once
// One simulation run: the facade that owns its Model (compiled once from the
// scenario, immutable), its State (everything that changes) and its Workspace
// (scratch of a step), and runs the fixed step pipeline (docs/SPEC.md §2.6,
// docs/ARCHITECTURE.md):
//
//   sense -> decide -> integrate -> advance leader/obstacles -> sync Bullet
//   -> communicate (broadcasts for the next step) -> contact checks -> metrics
//
// Every UAV decides from the same snapshot; phases run in parallel over UAVs
// with each UAV writing only its own slot, so results never depend on the
// thread count. A State can be taken (snapshot), put back (restore) and
// hashed; a run continued from a restored state is identical to the original.

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "starling/sim/model.hpp"
#include "starling/sim/phase_times.hpp"
#include "starling/sim/state.hpp"

namespace starling {

struct Workspace;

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
  Controller& controller() { return *model_.controller; }

  /// Everything that changes in the run, as it is now.
  const State& state() const { return state_; }
  /// A copy of the state, to restore() later into this or another Simulation of the same scenario.
  State snapshot() const { return state_; }
  /// Puts a state back (one of this scenario's: same UAV count, radio and
  /// sensor set-up; throws InputError otherwise) and syncs the Bullet world to it.
  /// Not restored: what observers keep (watched_reading(), reading()) and the
  /// external controller's commands, which belong to its caller.
  void restore(const State& state);
  /// The hash of state() (state_hash, XXH3 over every field).
  std::uint64_t state_hash() const { return starling::state_hash(state_); }

  const Model& model() const { return model_; }
  const Scenario& scenario() const { return model_.scenario; }
  std::int64_t step_index() const { return state_.step; }
  /// Simulated time, step * dt (never accumulated).
  double time() const { return model_.time(state_.step); }
  std::span<const UavState> uavs() const { return state_.uavs; }
  std::span<const Mode> modes() const { return state_.modes; }
  const LeaderReference& leader() const { return state_.leader.ref; }
  /// Metrics of the current state; per-obstacle minimum clearances beside them.
  const Metrics& metrics() const { return state_.metrics; }
  std::span<const double> obstacle_clearances() const { return state_.obstacle_clearance; }
  /// Per UAV: 1 if Bullet found its body touching an obstacle's safety zone now.
  std::span<const std::uint8_t> in_zone() const { return state_.contacts.in_zone; }
  const LimitCounts& limit_counts() const { return state_.limits; }
  /// Summed over UAVs in id order.
  PerceptionTotals perception_totals() const;
  RadioTotals radio_totals() const;
  const FaultTotals& fault_totals() const { return state_.faults_applied; }
  /// Per UAV: 0 once a `stop` fault took it out of the flight (it is then
  /// frozen in uavs(), out of the world, the radio and the metrics).
  std::span<const std::uint8_t> flying() const { return state_.flying; }
  /// What UAV i believes its position is (the truth without GNSS error).
  const Vec3& believed_position(int uav) const { return state_.believed_q[static_cast<std::size_t>(uav)]; }
  /// The wind UAV i feels now (m/s, ground = air + wind).
  Vec3 wind(int uav) const { return model_.wind.wind(state_.gust[static_cast<std::size_t>(uav)]); }

  /// Keeps the last scan of one UAV (for the renderer's overlay).
  void watch_rays(int uav);
  const SensorReading& watched_reading() const;
  /// Keeps every UAV's last scan from now on (reading()); off by default, it costs a copy per scan.
  void keep_readings();
  /// UAV i's last scan since keep_readings(); empty ranges before the first (and with the oracle sensor).
  const SensorReading& reading(int uav) const;
  const RayFan& ray_fan() const { return model_.sensor.fan(); }
  /// Wall time of each step phase, summed over every step() so far.
  const PhaseTimes& phase_times() const;
  /// The obstacle estimates UAV i decided with at the last step.
  std::span<const ObstacleEstimate> estimates(int uav) const {
    return state_.estimates[static_cast<std::size_t>(uav)];
  }

 private:
  Model model_;
  std::unique_ptr<Workspace> work_;
  State state_;
};

}  // namespace starling
