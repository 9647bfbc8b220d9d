#include "starling/sim/simulation.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "starling/sensing/oracle_sensor.hpp"
#include "starling/sim/initial_state.hpp"

namespace starling {

namespace {

struct Scratch {
  std::vector<int> candidates;
  SensorReading reading;
  PerceptionScratch perception;
  std::vector<ObstacleEstimate> truth;
  std::vector<NeighbourBroadcast> inbox;  ///< the deciding UAV's received broadcasts
};

std::string describe_fault(int uav, double t, const std::string& quantity) {
  std::ostringstream s;
  s << "non-finite " << quantity << " of UAV " << uav << " at t = " << format_double(t) << " s";
  return s.str();
}

}  // namespace

struct Simulation::Parallel {
  explicit Parallel(int threads) : arena(threads > 0 ? threads : tbb::info::default_concurrency()) {}
  tbb::task_arena arena;
  tbb::enumerable_thread_specific<Scratch> scratch;

  template <class Fn>
  void for_each(std::size_t n, Fn&& fn) {
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 16), [&](const tbb::blocked_range<std::size_t>& r) {
        Scratch& s = scratch.local();
        for (std::size_t i = r.begin(); i != r.end(); ++i) fn(i, s);
      });
    });
  }
};

Simulation::Simulation(const Scenario& scenario, int threads)
    : scenario_(scenario),
      uavs_(draw_initial_states(scenario)),
      modes_(uavs_.size(), Mode::collective),
      leader_(scenario.leader),
      world_(scenario.obstacles, scenario.swarm.count, scenario.vehicle.body_radius, scenario.safety_margin,
             scenario.sensor.mesh_tolerance),
      sensor_(scenario.sensor),
      perception_(uavs_.size(), Perception(scenario.sensor)),
      grid_(scenario.swarm.comm_range),
      parallel_(std::make_unique<Parallel>(threads)) {
  ControllerContext context;
  context.uav_count = scenario.swarm.count;
  context.dt = scenario.dt;
  context.vehicle = scenario.vehicle;
  context.sensor_range = scenario.sensor.range;
  controller_ = scenario.controller.params->make(context);
  const std::size_t n = uavs_.size();
  positions_.resize(n);
  estimates_.resize(n);
  broadcasts_.resize(n);
  heard_.resize(n);
  next_.resize(n);
  next_modes_.resize(n);
  hits_.resize(n);
  nearest_.resize(n);
  sensed_.resize(n);
  if (scenario.sensor.latency > 0.0 && scenario.sensor.type == SensorType::raycast)
    delays_.assign(n, ReadingDelay(scenario.sensor.latency, scenario.sensor.rate_hz));
  for (std::size_t i = 0; i < n; ++i) positions_[i] = uavs_[i].position;
  world_.sync(0.0, positions_);
  communicate();
  evaluate();
}

Simulation::~Simulation() = default;

std::span<const ObstacleEstimate> Simulation::estimates(int uav) const {
  return estimates_[static_cast<std::size_t>(uav)];
}

bool Simulation::sensor_due(std::int64_t k) const {
  // A reading whenever floor(t * rate) advances; the first step always reads.
  if (k == 0) return true;
  const double r = scenario_.sensor.rate_hz * scenario_.dt;
  return std::floor(static_cast<double>(k) * r + 1e-9) > std::floor(static_cast<double>(k - 1) * r + 1e-9);
}

void Simulation::sense() {
  const double t = time();
  const bool due = sensor_due(step_);
  const bool oracle = scenario_.sensor.type == SensorType::oracle;
  const bool delayed = !delays_.empty();
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch& s) {
    const UavState& u = uavs_[i];
    Perception& perception = perception_[i];
    if (due && oracle) {
      oracle_estimates(scenario_.obstacles, t, u.position, scenario_.sensor.range, s.truth);
      perception.update_from_truth(t, s.truth);
      ++sensed_[i].readings;
    } else if (due) {
      const ScanKey key{scenario_.seed, i, static_cast<std::uint64_t>(step_)};
      const ScanCounts c = sensor_.scan(world_, u.position, u.psi, t, key, s.candidates, s.reading);
      sensed_[i].returns += c.returns;
      sensed_[i].dropped_returns += c.dropped;
      if (static_cast<int>(i) == watched_uav_) watched_reading_ = s.reading;
      if (delayed) {
        delays_[i].push(s.reading);
      } else {
        perception.update(sensor_.fan(), s.reading, s.perception);
        ++sensed_[i].readings;
      }
    }
    if (delayed) {
      for (const SensorReading* r = delays_[i].arrived(t); r; r = delays_[i].arrived(t)) {
        perception.update(sensor_.fan(), *r, s.perception);
        ++sensed_[i].readings;
        delays_[i].pop();
      }
    }
    perception.estimates_at(t, u.position, estimates_[i]);
  });
}

PerceptionTotals Simulation::perception_totals() const {
  PerceptionTotals total;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    total.readings += sensed_[i].readings;
    total.returns += sensed_[i].returns;
    total.dropped_returns += sensed_[i].dropped_returns;
    total.tracks_confirmed += perception_[i].counts().confirmed;
    total.tracks_dropped += perception_[i].counts().dropped;
  }
  return total;
}

void Simulation::communicate() {
  // Broadcasts of the state just reached; they are what every UAV decides
  // from at the next step. The same neighbour query gives the metrics'
  // nearest-neighbour distances, so the grid is searched once per step.
  grid_.build(positions_);
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch&) {
    const UavState& u = uavs_[i];
    broadcasts_[i] = {static_cast<int>(i), u.position, velocity_vector(u), modes_[i]};
    std::vector<int>& heard = heard_[i];
    grid_.query(static_cast<int>(i), scenario_.swarm.comm_range, heard);
    double nearest2 = std::numeric_limits<double>::infinity();
    for (int j : heard) nearest2 = std::min(nearest2, (positions_[static_cast<std::size_t>(j)] - positions_[i]).squaredNorm());
    nearest_[i] = std::sqrt(nearest2);
  });
}

void Simulation::decide_and_integrate() {
  const double t = time();
  const LeaderReference leader = leader_.reference();
  std::vector<std::uint8_t> bad_command(uavs_.size(), 0);
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch& s) {
    const UavState& u = uavs_[i];
    s.inbox.clear();
    for (int j : heard_[i]) s.inbox.push_back(broadcasts_[static_cast<std::size_t>(j)]);
    DecisionInput in;
    in.t = t;
    in.self = {static_cast<int>(i), u.position, velocity_vector(u), u.V, u.psi, u.hdot};
    in.neighbours = s.inbox;
    in.obstacles = estimates_[i];
    in.leader = leader;
    const Decision d = controller_->decide(in);
    if (!all_finite(d.u)) {
      bad_command[i] = 1;
      return;
    }
    const AutopilotCommand c = solve_instruction(u, d.u, scenario_.vehicle);
    next_[i] = integrate(u, c, scenario_.vehicle, scenario_.dt, &hits_[i]);
    next_modes_[i] = d.mode;
  });
  // Faults are reported for the lowest UAV id, whatever the thread timing.
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (bad_command[i]) throw SimulationFault(describe_fault(static_cast<int>(i), t, "acceleration command u"));
    const UavState& n = next_[i];
    if (!all_finite(n.position) || !std::isfinite(n.psi) || !std::isfinite(n.V) || !std::isfinite(n.hdot))
      throw SimulationFault(describe_fault(static_cast<int>(i), t + scenario_.dt, "state (position, heading, speed or climb rate)"));
  }
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    limits_.turn_rate += hits_[i].turn_rate;
    limits_.speed += hits_[i].speed;
    limits_.climb += hits_[i].climb;
  }
  uavs_.swap(next_);
  modes_.swap(next_modes_);
}

void Simulation::evaluate() {
  contacts_ = world_.check_contacts();
  MetricsInput in;
  in.t = time();
  in.uavs = uavs_;
  in.modes = modes_;
  in.leader_position = leader_.reference().q;
  in.obstacles = scenario_.obstacles;
  in.contacts = &contacts_;
  in.min_uav_distance = *std::min_element(nearest_.begin(), nearest_.end());
  in.virtual_zone_clearance = scenario_.virtual_zone_clearance;
  metrics_ = compute_metrics(in, obstacle_clearance_);
}

void Simulation::step() {
  sense();
  decide_and_integrate();
  leader_.advance(time(), scenario_.dt);
  if (!all_finite(leader_.reference().q) || !all_finite(leader_.reference().p))
    throw SimulationFault("non-finite virtual leader position or velocity at t = " + format_double(time() + scenario_.dt) +
                          " s (check leader.velocity)");
  ++step_;
  for (std::size_t i = 0; i < uavs_.size(); ++i) positions_[i] = uavs_[i].position;
  world_.sync(time(), positions_);
  communicate();
  evaluate();
}

}  // namespace starling
