#include "starling/sensing/oracle_sensor.hpp"

#include <cmath>

#include "starling/sensing/wall_chain.hpp"

namespace starling {

void oracle_estimates(std::span<const ObstacleSpec> obstacles, double t, const Vec3& position, double range,
                      std::vector<ObstacleEstimate>& out) {
  out.clear();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const ObstacleSpec& o = obstacles[k];
    if (o.signed_distance(position, t) > range) continue;
    ObstacleEstimate e;
    e.track_id = static_cast<int>(k);
    if (o.shape == ShapeType::mesh) {
      const Vec3 c = o.center_at(t);
      Vec2 nearest;
      if (!nearest_on_cross_section(*o.mesh, position - c, nearest)) continue;
      const Vec2 away = nearest - horizontal(position - c);
      if (away.norm() <= 0.0) continue;  // on the surface: no direction to put the circle in
      e.center = horizontal(c) + nearest + kChainLinkRadius * away.normalized();
      e.radius = kChainLinkRadius;
    } else {
      const double r = o.cross_section_radius(position.z(), t);
      if (r <= 0.0) continue;
      e.center = horizontal(o.center_at(t));
      e.radius = r;
    }
    e.velocity = horizontal(o.velocity_at(t));
    const Vec2 d = e.center - horizontal(position);
    e.distance = d.norm();
    e.bearing = std::atan2(d.y(), d.x());
    out.push_back(e);
  }
}

}  // namespace starling
