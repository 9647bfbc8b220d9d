#include "starling/sensing/oracle_sensor.hpp"

#include <algorithm>
#include <cmath>

#include "starling/sensing/wall_chain.hpp"

namespace starling {

namespace {

/// m, how far inside a mesh's vertical span its cross-section is cut for a UAV
/// above or below it (a flat roof's plane itself cuts only the roof's edges).
constexpr double kCutInset = 1e-6;

}  // namespace

void oracle_estimates(std::span<const ObstacleSpec> obstacles, double t, const Vec3& position, double range,
                      std::vector<ObstacleEstimate>& out) {
  out.clear();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const ObstacleSpec& o = obstacles[k];
    if (o.signed_distance(position, t) > range) continue;
    ObstacleEstimate e;
    e.track_id = static_cast<int>(k);
    const Vec3 c = o.center_at(t);
    const VerticalExtent span = o.vertical_extent_about(c);
    e.bottom = span.bottom;
    e.top = span.top;
    const bool level = position.z() >= e.bottom && position.z() <= e.top;  // the UAV is within its span
    if (o.shape == ShapeType::mesh) {
      // Above or below it: the cross-section nearest the UAV's altitude.
      Vec3 cut = position - c;
      cut.z() = std::clamp(cut.z(), e.bottom - c.z() + kCutInset, e.top - c.z() - kCutInset);
      Vec2 nearest;
      if (!nearest_on_cross_section(*o.mesh, cut, nearest)) continue;
      const Vec2 away = nearest - horizontal(position - c);
      if (away.norm() <= 0.0) continue;  // on the surface: no direction to put the circle in
      e.center = horizontal(c) + nearest + kChainLinkRadius * away.normalized();
      e.radius = kChainLinkRadius;
    } else {
      // Above or below: the widest cross-section, so the prism holds the obstacle.
      const double r = level ? o.cross_section_radius(position.z(), t) : o.footprint_radius();
      if (r <= 0.0) continue;
      e.center = horizontal(c);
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
