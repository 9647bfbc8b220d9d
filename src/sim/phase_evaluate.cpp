// Phase "evaluate": the metrics of the step (of the UAVs still flying), from
// Bullet's contact checks (made alongside "communicate", see step.cpp).

#include <algorithm>

#include "step.hpp"

namespace starling::phase {

namespace {
constexpr std::size_t kClearanceBlock = 256;  // UAVs per block: one block up to 256 UAVs
}  // namespace

void evaluate(const Model& m, State& s, Workspace& w) {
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
  // The clearances, the metrics' one O(UAVs x obstacles) part, in blocks of a
  // fixed size on the pool; minima and counts are exact whatever the split and
  // the order. The UAVs go in the neighbour grid's cell order, so nearby ones
  // share a block and skip far obstacles together; once UAVs have stopped,
  // in.uavs holds the flying ones only, and they go in id order.
  place_obstacles(in, w.metrics);
  const std::size_t n = in.uavs.size(), blocks = (n + kClearanceBlock - 1) / kClearanceBlock;
  if (w.clearance_blocks.size() < blocks) w.clearance_blocks.resize(blocks);
  const std::span<const int> order = w.neighbours.build_order();
  const bool by_place = !s.any_stopped && order.size() == n;
  w.parallel.for_each(blocks, [&](std::size_t b, Scratch&) {
    const std::size_t begin = b * kClearanceBlock, end = std::min(n, (b + 1) * kClearanceBlock);
    if (by_place) clearances(in, w.metrics, order.subspan(begin, end - begin), w.clearance_blocks[b]);
    else clearances(in, w.metrics, begin, end, w.clearance_blocks[b]);
  });
  for (std::size_t b = 1; b < blocks; ++b) merge_clearances(w.clearance_blocks[0], w.clearance_blocks[b]);
  remember_seeds(w.clearance_blocks[0], w.metrics);
  s.metrics = finish_metrics(in, w.clearance_blocks[0], s.obstacle_clearance, w.metrics);
}

}  // namespace starling::phase
