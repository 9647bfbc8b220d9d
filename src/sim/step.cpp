// The fixed step pipeline (docs/SPEC.md §2.6, docs/ARCHITECTURE.md): a short
// list of named phases over (Model, State, Workspace), and the state a run
// starts from.

#include "step.hpp"

#include <chrono>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "starling/sim/initial_state.hpp"

namespace starling {

namespace {

/// The Bullet world's poses and its contact pass, serial in Bullet, on one
/// thread while the radio runs on the others: they share no data (Bullet reads
/// the body positions, writes the contacts; the radio reads the positions and
/// believed states, writes the rounds and neighbour lists), so the outputs are
/// the same whatever runs when. Returns the Bullet part's own seconds.
double sync_and_communicate(const Model& m, State& s, Workspace& w) {
  double bullet_seconds = 0.0;
  w.parallel.alongside(
      [&] {
        const auto start = PhaseTimes::Clock::now();
        w.world.sync(m.time(s.step), w.positions);
        w.world.check_contacts(s.contacts);
        bullet_seconds = std::chrono::duration<double>(PhaseTimes::Clock::now() - start).count();
      },
      [&] { phase::communicate(m, s, w); });
  return bullet_seconds;
}

/// Per-UAV slots of the state, with room so that steps do not allocate.
void size_state(const Model& m, State& s) {
  const std::size_t n = s.uavs.size();
  s.modes.assign(n, Mode::collective);
  s.perception.assign(n, Perception(m.scenario.sensor, m.scenario.ground_height));
  s.estimates.resize(n);
  s.controller.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.estimates[i].reserve(m.perceived);
    s.perception[i].reserve(m.perceived);
    s.controller[i].rotation.reserve(4);  // obstacles steered around at once: rarely more than one
  }
  if (m.delayed) s.delays.assign(n, ReadingDelay(m.scenario.sensor.latency, m.scenario.sensor.rate_hz));
  s.sensed.resize(n);
  s.rounds.resize(static_cast<std::size_t>(m.radio.delay_steps()) + 1);
  for (RadioRound& r : s.rounds) {
    r.broadcasts.resize(n);
    r.heard.resize(n);
  }
  if (!m.radio.ideal()) s.held.resize(n);
  s.radio_counts.resize(n);
  s.gnss_error.resize(n);
  s.gust.resize(n);
  s.believed_q.resize(n);
  s.believed_p.resize(n);
  s.flying.assign(n, 1);
  s.radio_ok.assign(n, 1);
  s.sensor_ok.assign(n, 1);
}

}  // namespace

State initial_state(const Model& m, Workspace& w) {
  State s;
  s.uavs = draw_initial_states(m.scenario);
  s.leader = m.leader.initial();
  size_state(m, s);
  for (std::size_t i = 0; i < s.uavs.size(); ++i) {
    s.gnss_error[i] = m.gnss.initial_error(i);
    s.gust[i] = m.wind.initial_gust(i);
    phase::believe(m, s, i, 0);
  }
  phase::apply_faults(m, s);
  phase::update_positions(m, s, w);
  sync_and_communicate(m, s, w);
  phase::evaluate(m, s, w);
  return s;
}

void step(const Model& m, State& s, Workspace& w) {
  PhaseTimes& times = w.phase_times;
  auto t = PhaseTimes::Clock::now();
  phase::sense(m, s, w);
  t = times.add(StepPhase::sense, t);
  phase::decide_and_integrate(m, s, w);
  t = times.add(StepPhase::decide_and_integrate, t);
  m.leader.advance(s.leader, m.time(s.step), m.scenario.dt);
  if (!all_finite(s.leader.ref.q) || !all_finite(s.leader.ref.p))
    throw SimulationFault("non-finite virtual leader position or velocity at t = " +
                          format_double(m.time(s.step) + m.scenario.dt) + " s (check leader.velocity)");
  ++s.step;
  t = times.add(StepPhase::leader, t);
  phase::apply_faults(m, s);
  phase::update_positions(m, s, w);
  t = times.add(StepPhase::world_sync, t);
  times.seconds[static_cast<std::size_t>(StepPhase::world_sync)] += sync_and_communicate(m, s, w);
  t = times.add(StepPhase::communicate, t);
  phase::evaluate(m, s, w);
  times.add(StepPhase::evaluate, t);
}

void sync_workspace(const Model& m, const State& s, Workspace& w) {
  phase::update_positions(m, s, w);
  w.world.sync(m.time(s.step), w.positions);
}

}  // namespace starling
