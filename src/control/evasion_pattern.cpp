#include "starling/control/evasion_pattern.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

PredictionSettings PredictionSettings::from(const StarlingParams& p, double sensor_range) {
  PredictionSettings s;
  s.geometry = p.geometry;
  s.velocity = p.prediction;
  s.inside = p.inside_policy;
  s.zone_reference = p.zone_reference;
  s.clearance = p.obstacle_clearance;
  s.R_d = p.R_d;
  s.sensor_range = sensor_range;
  s.margin = p.window_margin_deg * kPi / 180.0;
  if (p.c_r_latch_max_turn_deg < 180.0) s.latch_max_turn = p.c_r_latch_max_turn_deg * kPi / 180.0;
  return s;
}

double cone_half_angle(double us, double sa) { return std::asin(std::clamp(sa / us, -1.0, 1.0)); }

ConeTest test_collision_cone(const PredictionSettings& s, const Vec2& position, const Vec2& velocity,
                             const ObstacleEstimate& obstacle) {
  ConeTest c;
  const Vec2 to_centre = obstacle.center - position;
  const double us = to_centre.norm();  // R_im of (16), from the estimate
  const double zone = s.zone_radius(obstacle.radius);
  double sa = 0.0;  // radius of the circle the cone is tangent to
  if (s.geometry == PredictionGeometry::scope) {
    c.in_range = us <= zone;  // G1: "entered the scope of the obstacle"
    sa = obstacle.radius;
  } else {
    c.in_range = us - obstacle.radius <= s.sensor_range;  // G2: sensed, range to the surface
    sa = zone;
  }
  if (!c.in_range) return c;
  c.tested = s.velocity == PredictionVelocity::heading ? velocity : Vec2(velocity - obstacle.velocity);
  const double speed = c.tested.norm();
  if (speed < 1e-9 || us < 1e-9) return c;  // no direction to test
  c.chi = std::atan2(to_centre.y(), to_centre.x());
  if (us <= sa) {
    if (s.inside == InsidePolicy::none) return c;  // the cone is undefined inside its circle
    c.half_angle = 0.5 * kPi + s.margin;           // escape: any approach is turned to the tangent
  } else {
    c.half_angle = cone_half_angle(us, sa) + s.margin;
  }
  c.delta = wrap_angle(std::atan2(c.tested.y(), c.tested.x()) - c.chi);
  c.predicted = std::fabs(c.delta) <= c.half_angle;
  return c;
}

int rotation_direction(RotationPolicy policy, double delta) {
  switch (policy) {
    case RotationPolicy::nearest:
      return delta >= 0.0 ? 1 : -1;
    case RotationPolicy::fixed_cw:
      return -1;
    case RotationPolicy::fixed_ccw:
      return 1;
  }
  return 1;
}

Vec3 evasion_force(const StarlingParams& p, double theta, const Vec2& own_velocity, const Vec2& relative_velocity) {
  const Vec3 e = heading_unit(theta);
  Vec3 f = Vec3::Zero();
  if (p.evasion_form == EvasionForm::unit) {
    f = p.c5 * e;
  } else {
    // "Align the velocity with the tangent direction", keeping its magnitude.
    const Vec2& v = p.evasion_frame == EvasionFrame::ground ? own_velocity : relative_velocity;
    f = p.c5 * (v.norm() * e - Vec3(v.x(), v.y(), 0.0));
  }
  return p.evasion_direction == EvasionDirection::toward ? f : Vec3(-f);
}

EvasionOutcome evasion_pattern(const StarlingParams& p, const PredictionSettings& s, const SelfState& self,
                               std::span<const ObstacleEstimate> obstacles, RotationLatch* latch) {
  EvasionOutcome out;
  const Vec2 position = horizontal(self.q);
  const Vec2 velocity = horizontal(self.p);
  double best_gap = 0.0;
  ConeTest best;
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const ObstacleEstimate& o = obstacles[k];
    // Far above or below the UAV an obstacle is not in its way (the safety
    // filter, when on, still watches it).
    if (p.vertical_extent && !o.spans_altitude(self.q.z(), p.obstacle_clearance)) continue;
    const ConeTest c = test_collision_cone(s, position, velocity, o);
    out.near = out.near || c.in_range;
    if (!c.predicted) continue;
    const int fresh = rotation_direction(p.c_r_policy, c.delta);
    // The latch is against chattering at delta ~ 0. Once the tested velocity
    // has swung far to one side (a threat that reversed), the latched tangent
    // on the other side would turn it round, and the nearest one is taken.
    const bool keep = c.half_angle + std::fabs(c.delta) <= s.latch_max_turn;
    const int c_r = latch ? latch->resolve(o.track_id, fresh, keep) : fresh;
    const double gap = (o.center - position).norm() - o.radius;  // to the estimated surface
    // Strictly smaller: obstacles are sorted by track id, so the smallest id wins ties.
    if (out.obstacle < 0 || gap < best_gap) {
      out.obstacle = static_cast<int>(k);
      out.c_r = c_r;
      best_gap = gap;
      best = c;
    }
  }
  if (latch) latch->commit();
  if (out.obstacle < 0) return out;
  out.gamma = true;
  // (6): theta^t = psi + c_r |wrap(chi + c_r dphi - psi)| = chi + c_r dphi, the tangent UA or UB.
  out.theta = best.chi + out.c_r * best.half_angle;
  out.force = evasion_force(p, out.theta, velocity, best.tested);
  return out;
}

}  // namespace starling
