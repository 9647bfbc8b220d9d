#pragma once
// Random initial states (docs/MODEL.md, Vehicle: "Initial states"), from the scenario seed.

#include <vector>

#include "starling/scenario/scenario.hpp"
#include "starling/vehicle/fixed_wing.hpp"

namespace starling {

/// Draws `swarm.count` states uniformly in the init ranges, speeds clamped to
/// [v_min, v_max], positions by rejection so that no two centres are closer
/// than `init.min_separation`. Throws InputError if that cannot be achieved.
std::vector<UavState> draw_initial_states(const Scenario& scenario);

}  // namespace starling
