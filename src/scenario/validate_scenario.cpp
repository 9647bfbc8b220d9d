#include "scenario/loader_parts.hpp"

#include <algorithm>
#include <cmath>

#include "starling/common/number_format.hpp"

namespace starling::scenario_parts {

namespace {

/// The node of section.key, or of section.other_key, or of the section, or the root: where a
/// cross-field error is best reported.
YAML::Node key_node(const YAML::Node& root, const char* section, const char* key, const char* other_key) {
  const YAML::Node sec = root[section];
  if (!sec.IsMap()) return root;
  if (sec[key]) return sec[key];
  if (sec[other_key]) return sec[other_key];
  return sec;
}

}  // namespace

void validate_cross_fields(const Scenario& s, YamlMap& root) {
  const VehicleParams& v = s.vehicle;
  if (v.v_min > v.v_max)
    root.fail_at(root.node()["vehicle"].IsMap() ? root.node()["vehicle"]["v_min"] : root.node(), "vehicle.v_min", "expected v_min <= v_max, got v_min = " +
                 format_double(v.v_min) + " > v_max = " + format_double(v.v_max));
  const SensorConfig& sensor = s.sensor;
  if (sensor.confirm_hits > sensor.confirm_window)
    root.fail_at(key_node(root.node(), "sensor", "confirm_hits", "confirm_window"), "sensor.confirm_hits",
                 "expected confirm_hits <= confirm_window (M of N), got " + std::to_string(sensor.confirm_hits) + " > " +
                     std::to_string(sensor.confirm_window));
  // Explicit Euler of the autopilot lags is stable for dt < 2 tau; we ask for a
  // margin of 4x so that the discrete response stays close to the continuous one.
  const double tau_min = std::min({v.tau_v, v.tau_psi, v.tau_hdot, std::sqrt(v.tau_h)});
  if (s.dt > 0.5 * tau_min)
    root.fail("dt", "expected dt <= " + format_double(0.5 * tau_min) +
                        " s (half the fastest autopilot time constant), got " + format_double(s.dt));
  const double steps = s.duration / s.dt;
  if (std::fabs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps))
    root.fail("duration", "expected a multiple of dt = " + format_double(s.dt) + ", got " + format_double(s.duration));
  if (std::round(steps) > static_cast<double>(kMaxSteps))
    root.fail("duration", "expected at most " + std::to_string(kMaxSteps) + " steps, got " + format_double(std::round(steps)));
  const SwarmInit& in = s.swarm.init;
  // No obstacle may overlap the box the swarm starts in (inflated by the body radius).
  const Vec3 lo(in.x.lo - v.body_radius, in.y.lo - v.body_radius, in.h.lo - v.body_radius);
  const Vec3 hi(in.x.hi + v.body_radius, in.y.hi + v.body_radius, in.h.hi + v.body_radius);
  if (s.ground_height && lo.z() <= *s.ground_height)
    root.fail("ground", "the swarm's initial box (h from " + format_double(in.h.lo) + ", less the body radius) reaches the ground at height " + format_double(*s.ground_height));
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleSpec& o = s.obstacles[i];
    const Vec3 c = o.center_at(0.0);
    const Vec3 nearest = c.cwiseMax(lo).cwiseMin(hi);
    bool overlap = false;
    switch (o.shape) {
      case ShapeType::cylinder:
        overlap = (nearest - c).head<2>().norm() < o.radius + s.safety_margin && o.z_max + s.safety_margin >= lo.z() &&
                  o.z_min - s.safety_margin <= hi.z();
        break;
      case ShapeType::sphere:
        overlap = (nearest - c).norm() < o.radius + s.safety_margin;
        break;
      case ShapeType::box: {
        const Vec3 e = o.half_extents() + Vec3::Constant(s.safety_margin);
        overlap = ((c - e).array() <= hi.array()).all() && ((c + e).array() >= lo.array()).all();
        break;
      }
      case ShapeType::mesh: {  // its bounding box, grown by the margin
        const Vec3 m = Vec3::Constant(s.safety_margin);
        overlap = ((c + o.mesh->lo - m).array() <= hi.array()).all() && ((c + o.mesh->hi + m).array() >= lo.array()).all();
        break;
      }
    }
    if (overlap) {
      YAML::Node on = root.node()["obstacles"][i];
      root.fail_at(on, "obstacles." + std::to_string(i),
                   "obstacle overlaps the swarm's initial box x [" + format_double(in.x.lo) + ", " +
                       format_double(in.x.hi) + "], y [" + format_double(in.y.lo) + ", " + format_double(in.y.hi) +
                       "], h [" + format_double(in.h.lo) + ", " + format_double(in.h.hi) + "] at t = 0");
    }
  }
}

}  // namespace starling::scenario_parts
