#include "starling/metrics/metrics.hpp"

#include <algorithm>
#include <limits>

namespace starling {

double order_parameter(std::span<const Vec3> velocities) {
  const std::size_t n = velocities.size();
  if (n < 2) return 1.0;
  Vec3 sum = Vec3::Zero();
  double count = 0.0;  // unit vectors that exist (a zero velocity has no direction)
  for (const Vec3& v : velocities) {
    const double norm = v.norm();
    if (norm > 0.0) {
      sum += v / norm;
      count += 1.0;
    }
  }
  return (sum.squaredNorm() - count) / (static_cast<double>(n) * static_cast<double>(n - 1));
}

Metrics compute_metrics(const MetricsInput& in, std::vector<double>& per_obstacle_clearance) {
  MetricsScratch scratch;
  return compute_metrics(in, per_obstacle_clearance, scratch);
}

Metrics compute_metrics(const MetricsInput& in, std::vector<double>& per_obstacle_clearance, MetricsScratch& scratch) {
  place_obstacles(in, scratch);
  clearances(in, scratch, 0, in.uavs.size(), scratch.all);
  remember_seeds(scratch.all, scratch);
  return finish_metrics(in, scratch.all, per_obstacle_clearance, scratch);
}

void place_obstacles(const MetricsInput& in, MetricsScratch& scratch) {
  const std::size_t obstacle_count = in.obstacles.size();
  scratch.centers.resize(obstacle_count);
  scratch.half.resize(obstacle_count);
  scratch.seed_uav.resize(obstacle_count, -1);
  scratch.seed.resize(obstacle_count);
  for (std::size_t k = 0; k < obstacle_count; ++k) {
    scratch.centers[k] = in.obstacles[k].center_at(in.t);
    scratch.half[k] = in.obstacles[k].half_extents();
    const int u = scratch.seed_uav[k];
    scratch.seed[k] = u >= 0 && static_cast<std::size_t>(u) < in.uavs.size()
                          ? in.obstacles[k].signed_distance_from(in.uavs[static_cast<std::size_t>(u)].position,
                                                                 scratch.centers[k])
                          : std::numeric_limits<double>::infinity();
  }
}

void remember_seeds(const ClearanceBlock& all, MetricsScratch& scratch) {
  for (std::size_t k = 0; k < all.nearest_uav.size(); ++k)
    if (all.nearest_uav[k] >= 0) scratch.seed_uav[k] = all.nearest_uav[k];
}

namespace {

/// UAVs in groups of this many consecutive indices share one bounding box.
constexpr std::size_t kClearanceGroup = 32;

/// Exact minima without evaluating every (UAV, obstacle) distance: outside
/// an obstacle's bounding box, the distance to the box is a lower bound of
/// the signed distance, so a pair whose bound cannot lower the obstacle's
/// minimum, the block's minimum or this UAV's virtual-zone test is skipped.
/// The minima start from the seeds' distances, which some UAV has: they are
/// upper bounds of the true minima, so a pair they let skip cannot be one.
/// A group of UAVs first drops the obstacles that its own bounding box is too
/// far from for any of them; minima only fall, so what the group drops every
/// one of its UAVs would skip too.
template <class UavAt>
void clearances_of(const MetricsInput& in, const MetricsScratch& placed, std::size_t count, UavAt uav_at,
                   ClearanceBlock& out) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::size_t obstacle_count = in.obstacles.size();
  out.per_obstacle.assign(placed.seed.begin(), placed.seed.end());
  out.nearest_uav.assign(obstacle_count, -1);
  out.min = inf;
  for (const double d : placed.seed) out.min = std::min(out.min, d);
  out.virtual_zone_uavs = 0;
  const std::vector<Vec3>& centers = placed.centers;
  const std::vector<Vec3>& half = placed.half;
  const double zone = in.virtual_zone_clearance;
  for (std::size_t g = 0; g < count; g += kClearanceGroup) {
    const std::size_t g_end = std::min(count, g + kClearanceGroup);
    Vec3 lo = Vec3::Constant(inf), hi = Vec3::Constant(-inf);
    for (std::size_t u = g; u < g_end; ++u) {
      const Vec3& p = in.uavs[uav_at(u)].position;
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
    const Vec3 g_center = 0.5 * (lo + hi), g_half = 0.5 * (hi - lo);
    out.relevant.clear();
    for (std::size_t k = 0; k < obstacle_count; ++k) {
      const double bound2 = ((g_center - centers[k]).cwiseAbs() - (half[k] + g_half)).cwiseMax(0.0).squaredNorm();
      const double needed = std::max({out.per_obstacle[k], out.min, zone});
      if (bound2 > 0.0 && (needed <= 0.0 || bound2 > needed * needed * (1.0 + 1e-9))) continue;
      out.relevant.push_back(static_cast<int>(k));
    }
    for (std::size_t u = g; u < g_end; ++u) {
      const std::size_t i = uav_at(u);
      const Vec3& p = in.uavs[i].position;
      double nearest = inf;
      for (const int kk : out.relevant) {
        const auto k = static_cast<std::size_t>(kk);
        const double box2 = ((p - centers[k]).cwiseAbs() - half[k]).cwiseMax(0.0).squaredNorm();
        if (box2 > 0.0) {
          double needed = std::max(out.per_obstacle[k], out.min);
          if (nearest >= zone) needed = std::max(needed, zone);
          // Skip when the box distance exceeds `needed` (with slack for rounding): it cannot matter.
          if (needed <= 0.0 || box2 > needed * needed * (1.0 + 1e-9)) continue;
        }
        const double d = in.obstacles[k].signed_distance_from(p, centers[k]);
        if (d < out.per_obstacle[k]) out.per_obstacle[k] = d, out.nearest_uav[k] = static_cast<int>(i);
        nearest = std::min(nearest, d);
        out.min = std::min(out.min, d);
      }
      if (nearest < zone) ++out.virtual_zone_uavs;
    }
  }
}

}  // namespace

void clearances(const MetricsInput& in, const MetricsScratch& placed, std::size_t begin, std::size_t end,
                ClearanceBlock& out) {
  clearances_of(in, placed, end - begin, [begin](std::size_t u) { return begin + u; }, out);
}

void clearances(const MetricsInput& in, const MetricsScratch& placed, std::span<const int> uavs, ClearanceBlock& out) {
  clearances_of(in, placed, uavs.size(), [uavs](std::size_t u) { return static_cast<std::size_t>(uavs[u]); }, out);
}

void merge_clearances(ClearanceBlock& into, const ClearanceBlock& block) {
  for (std::size_t k = 0; k < into.per_obstacle.size(); ++k)
    if (block.per_obstacle[k] < into.per_obstacle[k])
      into.per_obstacle[k] = block.per_obstacle[k], into.nearest_uav[k] = block.nearest_uav[k];
  into.min = std::min(into.min, block.min);
  into.virtual_zone_uavs += block.virtual_zone_uavs;
}

Metrics finish_metrics(const MetricsInput& in, const ClearanceBlock& all, std::vector<double>& per_obstacle_clearance,
                       MetricsScratch& scratch) {
  Metrics m;
  m.t = in.t;
  const std::size_t n = in.uavs.size();
  std::vector<Vec3>& velocities = scratch.velocities;
  velocities.resize(n);
  Vec3 centroid = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    velocities[i] = velocity_vector(in.uavs[i]);
    centroid += in.uavs[i].position;
  }
  centroid /= static_cast<double>(n);
  m.order = order_parameter(velocities);
  m.tracking_error = (centroid - in.leader_position).norm();
  m.altitude_error = centroid.z() - in.leader_position.z();
  per_obstacle_clearance.assign(all.per_obstacle.begin(), all.per_obstacle.end());
  m.min_obstacle_clearance = all.min;
  m.virtual_zone_uavs = all.virtual_zone_uavs;
  if (in.contacts) {
    const int touching = static_cast<int>(std::count(in.contacts->in_zone.begin(), in.contacts->in_zone.end(), 1));
    m.safety = 1.0 - static_cast<double>(touching) / static_cast<double>(n);
    m.obstacle_contacts = in.contacts->obstacle_pairs;
    m.uav_contacts = in.contacts->uav_pairs;
  }
  m.min_uav_distance = in.min_uav_distance;
  for (Mode mode : in.modes) {
    m.evading += mode == Mode::evasion;
    m.following += mode == Mode::following;
  }
  return m;
}

}  // namespace starling
