// Phase "evaluate": Bullet's contact checks against the safety zones and
// between UAV bodies, and the metrics of the step (of the UAVs still flying).

#include <algorithm>

#include "step.hpp"

namespace starling::phase {

void evaluate(const Model& m, State& s, Workspace& w) {
  w.world.check_contacts(s.contacts);
  MetricsInput in;
  in.t = m.time(s.step);
  in.uavs = s.uavs;
  in.modes = s.modes;
  if (s.any_stopped) {  // the metrics are of the UAVs still flying
    w.flying_uavs.clear();
    w.flying_modes.clear();
    for (std::size_t i = 0; i < s.uavs.size(); ++i) {
      if (!s.flying[i]) continue;
      w.flying_uavs.push_back(s.uavs[i]);
      w.flying_modes.push_back(s.modes[i]);
    }
    if (w.flying_uavs.empty()) {  // nobody left: the last metrics stand
      s.metrics.t = in.t;
      return;
    }
    in.uavs = w.flying_uavs;
    in.modes = w.flying_modes;
  }
  in.leader_position = s.leader.ref.q;
  in.obstacles = m.scenario.obstacles;
  in.contacts = &s.contacts;
  in.min_uav_distance = *std::min_element(w.nearest.begin(), w.nearest.end());
  in.virtual_zone_clearance = m.scenario.virtual_zone_clearance;
  s.metrics = compute_metrics(in, s.obstacle_clearance, w.metrics);
}

}  // namespace starling::phase
