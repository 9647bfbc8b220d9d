// Phase "decide and integrate": each UAV decides from its believed state, the
// broadcasts it received and its estimates; the instruction solver and the
// kinematics take the true state to the next step.

#include <cmath>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "step.hpp"

namespace starling::phase {

namespace {

std::string describe_fault(int uav, double t, const std::string& quantity) {
  std::ostringstream s;
  s << "non-finite " << quantity << " of UAV " << uav << " at t = " << format_double(t) << " s";
  return s.str();
}

/// Faults are reported for the lowest UAV id, whatever the thread timing.
void check_finite(const Model& m, const State& s, const Workspace& w) {
  const double t = m.time(s.step);
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    if (w.bad_command[i]) throw SimulationFault(describe_fault(static_cast<int>(i), t, "acceleration command u"));
    const UavState& n = w.next[i];
    if (!all_finite(n.position) || !std::isfinite(n.psi) || !std::isfinite(n.V) || !std::isfinite(n.hdot))
      throw SimulationFault(
          describe_fault(static_cast<int>(i), t + m.scenario.dt, "state (position, heading, speed or climb rate)"));
  }
}

}  // namespace

void gather_input(const Model& m, const State& s, std::size_t i, std::vector<NeighbourBroadcast>& inbox,
                  DecisionInput& in) {
  if (m.radio.ideal()) {
    inbox.clear();
    const RadioRound& r = s.rounds[0];
    for (int j : r.heard[i]) inbox.push_back(r.broadcasts[static_cast<std::size_t>(j)]);
  } else {
    m.radio.inbox(s.held[i], s.step, inbox);
  }
  const UavState& u = s.uavs[i];
  in.t = m.time(s.step);
  in.self = {static_cast<int>(i), s.believed_q[i], s.believed_p[i], u.V, u.psi, u.hdot};
  in.neighbours = inbox;
  in.obstacles = s.estimates[i];
  in.leader = s.leader.ref;
}

void decide_and_integrate(const Model& m, State& s, Workspace& w) {
  const double dt = m.scenario.dt;
  const Controller& controller = *m.controller;
  w.bad_command.assign(s.uavs.size(), 0);
  w.parallel.for_each(s.uavs.size(), [&](std::size_t i, Scratch& x) {
    const UavState& u = s.uavs[i];
    if (!s.flying[i]) {  // frozen where it stopped
      w.next[i] = u;
      w.next_modes[i] = s.modes[i];
      w.hits[i] = {};
      return;
    }
    DecisionInput in;
    gather_input(m, s, i, x.inbox, in);
    const Decision d = controller.decide(in, s.controller[i]);
    if (!all_finite(d.u)) {
      w.bad_command[i] = 1;
      return;
    }
    // The autopilot holds the altitude the UAV believes; the world moves the truth.
    UavState navigation = u;
    navigation.position = s.believed_q[i];
    const AutopilotCommand c = solve_instruction(navigation, d.u, m.scenario.vehicle);
    UavState& n = w.next[i];
    n = integrate(u, c, m.scenario.vehicle, dt, &w.hits[i]);
    w.next_modes[i] = d.mode;
    // Each UAV advances its own condition states, keyed by the step they reach.
    const auto k1 = static_cast<std::uint64_t>(s.step + 1);
    if (m.wind.active()) {
      n.position += dt * m.wind.wind(s.gust[i]);  // ground = air + wind
      s.gust[i] = m.wind.next_gust(s.gust[i], i, k1);
    }
    if (m.gnss.active()) s.gnss_error[i] = m.gnss.next_error(s.gnss_error[i], i, k1);
  });
  check_finite(m, s, w);
  for (const LimitHits& h : w.hits) {
    s.limits.turn_rate += h.turn_rate;
    s.limits.speed += h.speed;
    s.limits.climb += h.climb;
  }
  s.uavs.swap(w.next);
  s.modes.swap(w.next_modes);
  w.parallel.for_each(
      s.uavs.size(), [&](std::size_t i, Scratch&) { believe(m, s, i, static_cast<std::uint64_t>(s.step + 1)); },
      kCheapLoopSerialBelow);
}

}  // namespace starling::phase
