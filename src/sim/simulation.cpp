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

  /// Room for a reading of `rays`, every obstacle and `neighbours` broadcasts.
  void reserve(std::size_t rays, std::size_t obstacles, std::size_t neighbours) {
    candidates.reserve(obstacles);
    reading.ranges.reserve(rays);
    perception.reserve(rays);
    truth.reserve(obstacles);
    inbox.reserve(neighbours);
  }
};

std::string describe_fault(int uav, double t, const std::string& quantity) {
  std::ostringstream s;
  s << "non-finite " << quantity << " of UAV " << uav << " at t = " << format_double(t) << " s";
  return s.str();
}

}  // namespace

struct Simulation::Parallel {
  Parallel(int threads, std::size_t rays, std::size_t obstacles, std::size_t neighbours)
      : arena(threads > 0 ? threads : tbb::info::default_concurrency()), scratch([=] {
          Scratch s;
          s.reserve(rays, obstacles, neighbours);
          return s;
        }) {}
  tbb::task_arena arena;
  tbb::enumerable_thread_specific<Scratch> scratch;  // one per worker thread, made with room to spare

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
             scenario.sensor.mesh_tolerance, scenario.ground_height),
      sensor_(scenario.sensor),
      perception_(uavs_.size(), Perception(scenario.sensor, scenario.ground_height)),
      grid_(scenario.radio.range),
      radio_(scenario.radio, scenario.dt, scenario.seed, uavs_.size()),
      gnss_model_(scenario.gnss, scenario.dt, scenario.seed),
      wind_model_(scenario.wind, scenario.dt, scenario.seed),
      parallel_(std::make_unique<Parallel>(threads, sensor_.fan().size(), scenario.obstacles.size(),
                                           std::min<std::size_t>(static_cast<std::size_t>(scenario.swarm.count), 256))) {
  ControllerContext context;
  context.uav_count = scenario.swarm.count;
  context.dt = scenario.dt;
  context.vehicle = scenario.vehicle;
  context.sensor_range = scenario.sensor.range;
  controller_ = scenario.controller.params->make(context);
  const std::size_t n = uavs_.size();
  positions_.resize(n);
  estimates_.resize(n);
  // Room for the obstacles a UAV perceives at once, so steps do not allocate
  // (bounded: a flock of 10,000 among hundreds of obstacles sees few each).
  const std::size_t perceived = std::min<std::size_t>(scenario.obstacles.size(), 8) + 4;
  for (std::size_t i = 0; i < n; ++i) {
    estimates_[i].reserve(perceived);
    perception_[i].reserve(perceived);
  }
  rounds_.resize(static_cast<std::size_t>(radio_.delay_steps()) + 1);
  for (RadioRound& r : rounds_) {
    r.broadcasts.resize(n);
    r.heard.resize(n);
  }
  radio_counts_.resize(n);
  next_.resize(n);
  next_modes_.resize(n);
  hits_.resize(n);
  nearest_.resize(n);
  sensed_.resize(n);
  if (scenario.sensor.latency > 0.0 && scenario.sensor.type == SensorType::raycast)
    delays_.assign(n, ReadingDelay(scenario.sensor.latency, scenario.sensor.rate_hz));
  gnss_error_.resize(n);
  gust_.resize(n);
  believed_q_.resize(n);
  believed_p_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    gnss_error_[i] = gnss_model_.initial_error(i);
    gust_[i] = wind_model_.initial_gust(i);
    believe(i, 0);
  }
  flying_.assign(n, 1);
  radio_ok_.assign(n, 1);
  sensor_ok_.assign(n, 1);
  faults_ = scenario.faults;
  std::stable_sort(faults_.begin(), faults_.end(), [](const FaultSpec& a, const FaultSpec& b) { return a.at < b.at; });
  apply_faults();
  update_positions();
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

void Simulation::sense_ahead() { sense(); }

void Simulation::sense() {
  if (sensed_step_ == step_) return;  // done ahead by sense_ahead()
  sensed_step_ = step_;
  const double t = time();
  const bool due = sensor_due(step_);
  const bool oracle = scenario_.sensor.type == SensorType::oracle;
  const bool delayed = !delays_.empty();
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch& s) {
    if (!flying_[i]) return;
    const UavState& u = uavs_[i];
    const Vec3& believed = believed_q_[i];
    Perception& perception = perception_[i];
    if (due && oracle) {
      oracle_estimates(scenario_.obstacles, t, u.position, scenario_.sensor.range, s.truth);
      if (!sensor_ok_[i]) s.truth.clear();
      perception.update_from_truth(t, s.truth);
      ++sensed_[i].readings;
    } else if (due) {
      ScanCounts c;
      if (sensor_ok_[i]) {
        const ScanKey key{scenario_.seed, i, static_cast<std::uint64_t>(step_)};
        c = sensor_.scan(world_, u.position, u.psi, t, key, s.candidates, s.reading);
      } else {  // a failed sensor still delivers scans, with no returns
        s.reading.time = t;
        s.reading.heading = u.psi;
        s.reading.ranges.assign(sensor_.fan().size(), kNoReturn);
      }
      // Rays leave from the true position; perception reads the hits from
      // where the UAV believes it is.
      s.reading.origin = believed;
      sensed_[i].returns += c.returns;
      sensed_[i].dropped_returns += c.dropped;
      if (static_cast<int>(i) == watched_uav_) watched_reading_ = s.reading;
      if (!readings_.empty()) readings_[i] = s.reading;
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
    perception.estimates_at(t, believed, estimates_[i]);
  });
}

void Simulation::communicate() {
  // Broadcasts of the state just reached (as each UAV believes it); they are
  // what every UAV decides from at the next step. The same neighbour query
  // (true positions) gives the metrics' nearest-neighbour distances, so the
  // grid is searched once per step.
  grid_.build(positions_);
  const std::int64_t k = step_;
  RadioRound& round = round_at(k);
  round.step = k;
  round.sent = radio_.sends_at(k);
  const bool ideal = radio_.ideal();
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch&) {
    round.broadcasts[i] = {static_cast<int>(i), believed_q_[i], believed_p_[i], modes_[i]};
    std::vector<int>& heard = round.heard[i];
    if (!flying_[i]) {
      heard.clear();
      nearest_[i] = std::numeric_limits<double>::infinity();
      return;
    }
    grid_.query(static_cast<int>(i), scenario_.radio.range, heard);
    if (any_stopped_) std::erase_if(heard, [&](int j) { return !flying_[static_cast<std::size_t>(j)]; });
    double nearest2 = std::numeric_limits<double>::infinity();
    for (int j : heard) nearest2 = std::min(nearest2, (positions_[static_cast<std::size_t>(j)] - positions_[i]).squaredNorm());
    nearest_[i] = std::sqrt(nearest2);
    // Who could hear whom: a silent radio neither sends nor receives.
    if (!round.sent || !radio_ok_[i]) heard.clear();
    else if (any_radio_fault_) std::erase_if(heard, [&](int j) { return !radio_ok_[static_cast<std::size_t>(j)]; });
    RadioTotals& counts = radio_counts_[i];
    if (round.sent && radio_ok_[i]) ++counts.broadcasts;
    if (ideal) {
      counts.in_range += static_cast<std::int64_t>(heard.size());
      counts.received += static_cast<std::int64_t>(heard.size());
    }
  });
  if (ideal) return;
  // Delivery reads every sender's slot of the round, so it runs after the round is written.
  const std::int64_t from = k - radio_.delay_steps();
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch&) {
    if (from >= 0 && flying_[i] && radio_ok_[i]) {
      const RadioRound& r = round_at(from);
      if (r.step == from && r.sent) radio_.receive(static_cast<int>(i), from, r.heard[i], r.broadcasts, radio_counts_[i]);
    }
    radio_.forget(static_cast<int>(i), k);
  });
}

void Simulation::gather_input(std::size_t i, std::vector<NeighbourBroadcast>& inbox, DecisionInput& in) const {
  if (radio_.ideal()) {
    inbox.clear();
    const RadioRound& r = rounds_[0];
    for (int j : r.heard[i]) inbox.push_back(r.broadcasts[static_cast<std::size_t>(j)]);
  } else {
    radio_.inbox(static_cast<int>(i), step_, inbox);
  }
  const UavState& u = uavs_[i];
  in.t = time();
  in.self = {static_cast<int>(i), believed_q_[i], believed_p_[i], u.V, u.psi, u.hdot};
  in.neighbours = inbox;
  in.obstacles = estimates_[i];
  in.leader = leader_.reference();
}

DecisionInput Simulation::decision_input(int uav, std::vector<NeighbourBroadcast>& inbox) const {
  DecisionInput in;
  gather_input(static_cast<std::size_t>(uav), inbox, in);
  return in;
}

void Simulation::decide_and_integrate() {
  const double t = time();
  std::vector<std::uint8_t>& bad_command = bad_command_;
  bad_command.assign(uavs_.size(), 0);
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch& s) {
    const UavState& u = uavs_[i];
    if (!flying_[i]) {  // frozen where it stopped
      next_[i] = u;
      next_modes_[i] = modes_[i];
      hits_[i] = {};
      return;
    }
    DecisionInput in;
    gather_input(i, s.inbox, in);
    const Decision d = controller_->decide(in);
    if (!all_finite(d.u)) {
      bad_command[i] = 1;
      return;
    }
    // The autopilot holds the altitude the UAV believes; the world moves the truth.
    UavState navigation = u;
    navigation.position = believed_q_[i];
    const AutopilotCommand c = solve_instruction(navigation, d.u, scenario_.vehicle);
    UavState& n = next_[i];
    n = integrate(u, c, scenario_.vehicle, scenario_.dt, &hits_[i]);
    next_modes_[i] = d.mode;
    // Each UAV advances its own condition states, keyed by the step they reach.
    const auto k1 = static_cast<std::uint64_t>(step_ + 1);
    if (wind_model_.active()) {
      n.position += scenario_.dt * wind_model_.wind(gust_[i]);  // ground = air + wind
      gust_[i] = wind_model_.next_gust(gust_[i], i, k1);
    }
    if (gnss_model_.active()) gnss_error_[i] = gnss_model_.next_error(gnss_error_[i], i, k1);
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
  parallel_->for_each(uavs_.size(), [&](std::size_t i, Scratch&) { believe(i, static_cast<std::uint64_t>(step_ + 1)); });
}

void Simulation::evaluate() {
  world_.check_contacts(contacts_);
  MetricsInput in;
  in.t = time();
  in.uavs = uavs_;
  in.modes = modes_;
  if (any_stopped_) {  // the metrics are of the UAVs still flying
    flying_uavs_.clear();
    flying_modes_.clear();
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      if (!flying_[i]) continue;
      flying_uavs_.push_back(uavs_[i]);
      flying_modes_.push_back(modes_[i]);
    }
    if (flying_uavs_.empty()) {  // nobody left: the last metrics stand
      metrics_.t = time();
      return;
    }
    in.uavs = flying_uavs_;
    in.modes = flying_modes_;
  }
  in.leader_position = leader_.reference().q;
  in.obstacles = scenario_.obstacles;
  in.contacts = &contacts_;
  in.min_uav_distance = *std::min_element(nearest_.begin(), nearest_.end());
  in.virtual_zone_clearance = scenario_.virtual_zone_clearance;
  metrics_ = compute_metrics(in, obstacle_clearance_, metrics_scratch_);
}

void Simulation::step() {
  sense();
  decide_and_integrate();
  leader_.advance(time(), scenario_.dt);
  if (!all_finite(leader_.reference().q) || !all_finite(leader_.reference().p))
    throw SimulationFault("non-finite virtual leader position or velocity at t = " + format_double(time() + scenario_.dt) +
                          " s (check leader.velocity)");
  ++step_;
  apply_faults();
  update_positions();
  world_.sync(time(), positions_);
  communicate();
  evaluate();
}

}  // namespace starling
