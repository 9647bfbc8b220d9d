#pragma once
// The step pipeline as functions of (Model, State, Workspace): the model is
// read only, the state advanced, the workspace used as scratch. Simulation
// is the facade that owns the three (docs/ARCHITECTURE.md).

#include <vector>

#include "starling/sim/model.hpp"
#include "starling/sim/state.hpp"
#include "workspace.hpp"

namespace starling {

/// The state at step 0: drawn initial states, faults due at t = 0 applied,
/// the first broadcasts sent and the state evaluated.
State initial_state(const Model& m, Workspace& w);
/// One step of dt: sense, decide and integrate, advance, faults, then Bullet's
/// sync and contact pass alongside communicate, then evaluate.
void step(const Model& m, State& s, Workspace& w);
/// Brings the workspace in line with a state put in place from outside (restore):
/// the Bullet world gets the state's obstacle and UAV poses.
void sync_workspace(const Model& m, const State& s, Workspace& w);

namespace phase {

// Swarm sizes below which a phase's loop runs on the calling thread
// (Parallel::for_each): where the whole loop costs about as much as a fork
// and join (microseconds). A UAV's navigation update takes ~0.1 us, its radio
// round ~1 us with 50 neighbours.
inline constexpr std::size_t kCheapLoopSerialBelow = 1024;
inline constexpr std::size_t kRadioLoopSerialBelow = 128;

/// Sensing of the current step (skipped if done already, see sense_ahead).
void sense(const Model& m, State& s, Workspace& w);
/// Decisions from the current state and integration to the next step's states.
void decide_and_integrate(const Model& m, State& s, Workspace& w);
/// Faults whose time has come.
void apply_faults(const Model& m, State& s);
/// Where the world places each UAV's body (stopped ones are parked apart).
void update_positions(const Model& m, const State& s, Workspace& w);
/// Broadcasts of the state just reached, for the next step.
void communicate(const Model& m, State& s, Workspace& w);
/// The metrics of the current state (its contacts already checked).
void evaluate(const Model& m, State& s, Workspace& w);
/// UAV i's navigation solution at step k.
void believe(const Model& m, State& s, std::size_t i, std::uint64_t k);
/// What UAV i decides from at the current step; its neighbours go into `inbox`.
void gather_input(const Model& m, const State& s, std::size_t i, std::vector<NeighbourBroadcast>& inbox,
                  DecisionInput& in);

}  // namespace phase
}  // namespace starling
