#pragma once
// Everything that changes in a run, as one value (docs/ARCHITECTURE.md, "The
// data of a step"): a State can be copied, restored into a Simulation of the
// same scenario and hashed. What is fixed lives in the Model; what is only
// scratch of one step lives in the Workspace, rebuilt from Model + State.
//
// A new field goes into State::visit too: the hash (state_hash.cpp) and the
// tests read the field list from there.

#include <cstdint>
#include <vector>

#include "starling/control/controller.hpp"
#include "starling/leader/virtual_leader.hpp"
#include "starling/metrics/metrics.hpp"
#include "starling/sensing/perception.hpp"
#include "starling/sensing/reading_delay.hpp"
#include "starling/sim/radio.hpp"
#include "starling/vehicle/fixed_wing.hpp"
#include "starling/vehicle/gnss.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

/// Totals of the range sensors and trackers over the run (summary.json, "perception").
struct PerceptionTotals {
  std::int64_t readings = 0;          ///< scans delivered to perception
  std::int64_t returns = 0;           ///< rays that returned a range
  std::int64_t dropped_returns = 0;   ///< rays that struck a surface but were lost to dropout
  std::int64_t tracks_confirmed = 0;  ///< tracks reported after M of N
  std::int64_t tracks_dropped = 0;    ///< reported tracks deleted (K misses, out of range or memory)
  std::int64_t track_manoeuvres = 0;  ///< filter restarts on a measurement beyond sensor.track_manoeuvre_sigma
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

/// The random streams are counter-based (keyed by seed, stream, UAV and step),
/// so they hold no state of their own: the step index is their counter.
struct State {
  std::int64_t step = 0;
  std::int64_t sensed_step = -1;  ///< the step whose sensing is done (sense_ahead)

  // The flight: true states and patterns, the leader.
  std::vector<UavState> uavs;
  std::vector<Mode> modes;
  LeaderState leader;

  // Perception per UAV: tracks, readings in flight, the estimates decided with.
  std::vector<Perception> perception;
  std::vector<ReadingDelay> delays;  ///< only with sensor latency
  std::vector<PerceptionTotals> sensed;  ///< readings, returns, dropped (tracker counts live in perception)
  std::vector<std::vector<ObstacleEstimate>> estimates;

  std::vector<ControllerMemory> controller;  ///< per UAV: the controller's latches

  // The radio: the last delay_steps + 1 rounds (a ring by step), the
  // receivers' memories (imperfect radio only) and per-receiver counts.
  std::vector<RadioRound> rounds;
  std::vector<RadioMemory> held;
  std::vector<RadioTotals> radio_counts;

  // Flight conditions (docs/MODEL.md): own-state estimate, wind, faults.
  std::vector<GnssError> gnss_error;  ///< m, the current position error
  std::vector<Vec3> gust;             ///< m/s, the current gust
  std::vector<Vec3> believed_q;       ///< m, navigation solution: position
  std::vector<Vec3> believed_p;       ///< m/s, navigation solution: ground velocity
  std::size_t next_fault = 0;         ///< index into Model::faults
  FaultTotals faults_applied;
  std::vector<std::uint8_t> flying, radio_ok, sensor_ok;
  bool any_stopped = false;
  bool any_radio_fault = false;

  LimitCounts limits;

  // The evaluation of the current state (what the recorder writes). Kept, not
  // recomputed: once every UAV has stopped the last metrics stand.
  Metrics metrics;
  std::vector<double> obstacle_clearance;
  ContactReport contacts;

  RadioRound& round_at(std::int64_t k) { return rounds[static_cast<std::size_t>(k) % rounds.size()]; }
  const RadioRound& round_at(std::int64_t k) const { return rounds[static_cast<std::size_t>(k) % rounds.size()]; }

  /// Calls v(name, field) for every field, in declaration order: the one list
  /// the hash and the tests share. Self is State or const State.
  template <class Self, class V>
  static void visit(Self& s, V&& v) {
    v("step", s.step);
    v("sensed_step", s.sensed_step);
    v("uavs", s.uavs);
    v("modes", s.modes);
    v("leader", s.leader);
    v("perception", s.perception);
    v("delays", s.delays);
    v("sensed", s.sensed);
    v("estimates", s.estimates);
    v("controller", s.controller);
    v("rounds", s.rounds);
    v("held", s.held);
    v("radio_counts", s.radio_counts);
    v("gnss_error", s.gnss_error);
    v("gust", s.gust);
    v("believed_q", s.believed_q);
    v("believed_p", s.believed_p);
    v("next_fault", s.next_fault);
    v("faults_applied", s.faults_applied);
    v("flying", s.flying);
    v("radio_ok", s.radio_ok);
    v("sensor_ok", s.sensor_ok);
    v("any_stopped", s.any_stopped);
    v("any_radio_fault", s.any_radio_fault);
    v("limits", s.limits);
    v("metrics", s.metrics);
    v("obstacle_clearance", s.obstacle_clearance);
    v("contacts", s.contacts);
  }
};

/// A deterministic 64-bit hash (XXH3) of every field of `state`, field by
/// field (doubles by their bit pattern, containers with their sizes), so it
/// never reads padding and does not depend on capacity or thread count.
std::uint64_t state_hash(const State& state);

/// The hash of each field on its own (State::visit order): which field two
/// states differ in.
std::vector<std::pair<const char*, std::uint64_t>> state_field_hashes(const State& state);

}  // namespace starling
