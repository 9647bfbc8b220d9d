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
  Metrics m;
  m.t = in.t;
  const std::size_t n = in.uavs.size();
  std::vector<Vec3> velocities(n);
  Vec3 centroid = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    velocities[i] = velocity_vector(in.uavs[i]);
    centroid += in.uavs[i].position;
  }
  centroid /= static_cast<double>(n);
  m.order = order_parameter(velocities);
  m.tracking_error = (centroid - in.leader_position).norm();
  m.altitude_error = centroid.z() - in.leader_position.z();

  const double inf = std::numeric_limits<double>::infinity();
  per_obstacle_clearance.assign(in.obstacles.size(), inf);
  m.min_obstacle_clearance = inf;
  std::vector<Vec3> centers(in.obstacles.size());
  for (std::size_t k = 0; k < in.obstacles.size(); ++k) centers[k] = in.obstacles[k].center_at(in.t);
  for (std::size_t i = 0; i < n; ++i) {
    double nearest = inf;
    for (std::size_t k = 0; k < in.obstacles.size(); ++k) {
      const double d = in.obstacles[k].signed_distance_from(in.uavs[i].position, centers[k]);
      per_obstacle_clearance[k] = std::min(per_obstacle_clearance[k], d);
      nearest = std::min(nearest, d);
    }
    m.min_obstacle_clearance = std::min(m.min_obstacle_clearance, nearest);
    if (nearest < in.virtual_zone_clearance) ++m.virtual_zone_uavs;
  }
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
