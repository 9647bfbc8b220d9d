#pragma once
// A SceneSnapshot of a live Simulation (read only: rendering never changes a run).

#include "starling/render/scene_snapshot.hpp"
#include "starling/sim/simulation.hpp"

namespace starling::render {

/// Obstacles where they are now, UAVs with their modes, the leader, the
/// overlay values and, if watched_uav >= 0, that UAV's last ray fan (the
/// Simulation must have been told to watch it). Trails are left empty.
SceneSnapshot snapshot_from_simulation(const Simulation& sim, int watched_uav = -1);

/// The scene-level part shared with recorded runs: obstacle views at time t.
std::vector<ObstacleView> obstacle_views(const std::vector<ObstacleSpec>& obstacles, double t);

}  // namespace starling::render
