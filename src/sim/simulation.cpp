// Simulation, the facade over (Model, State, Workspace): the step pipeline
// itself is in step.cpp and the phase_*.cpp files.

#include "starling/sim/simulation.hpp"

#include "starling/common/errors.hpp"
#include "step.hpp"

namespace starling {

Simulation::Simulation(const Scenario& scenario, int threads)
    : model_(scenario), work_(std::make_unique<Workspace>(model_, threads)), state_(initial_state(model_, *work_)) {}

Simulation::~Simulation() = default;

void Simulation::step() { starling::step(model_, state_, *work_); }

void Simulation::sense_ahead() { phase::sense(model_, state_, *work_); }

DecisionInput Simulation::decision_input(int uav, std::vector<NeighbourBroadcast>& inbox) const {
  DecisionInput in;
  phase::gather_input(model_, state_, static_cast<std::size_t>(uav), inbox, in);
  return in;
}

void Simulation::restore(const State& s) {
  // A state of another set-up would index out of its slots: refuse it whole.
  const State& own = state_;
  const bool fits = s.uavs.size() == own.uavs.size() && s.rounds.size() == own.rounds.size() &&
                    s.held.size() == own.held.size() && s.delays.size() == own.delays.size() &&
                    s.obstacle_clearance.size() == own.obstacle_clearance.size() &&
                    s.next_fault <= model_.faults.size();
  if (!fits) throw InputError("restore: the state is not one of scenario '" + model_.scenario.name + "'");
  state_ = s;
  sync_workspace(model_, state_, *work_);
}

void Simulation::watch_rays(int uav) { work_->watched_uav = uav; }

const PhaseTimes& Simulation::phase_times() const { return work_->phase_times; }

const SensorReading& Simulation::watched_reading() const { return work_->watched_reading; }

void Simulation::keep_readings() { work_->readings.resize(state_.uavs.size()); }

const SensorReading& Simulation::reading(int uav) const { return work_->readings[static_cast<std::size_t>(uav)]; }

}  // namespace starling
