#pragma once
// Evasion pattern of the starling controller (SPEC.md §3.6 and §4, eqs. 5-8,
// 16-17, 22): collision prediction against each perceived obstacle, the
// rotation direction c_r, the turn to the tangent of the virtual zone and the
// obstacle term f_obs. Works on ObstacleEstimate only (Decision 4); every
// obstacle is treated as a vertical cylinder of its estimated cross-section
// (A13), so only horizontal quantities enter.

#include <limits>
#include <span>

#include "starling/control/controller.hpp"
#include "starling/control/rotation_latch.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

/// The prediction switches of StarlingParams plus the sensor range.
struct PredictionSettings {
  PredictionGeometry geometry = PredictionGeometry::virtual_zone;
  PredictionVelocity velocity = PredictionVelocity::relative_velocity;
  InsidePolicy inside = InsidePolicy::escape;
  ZoneReference zone_reference = ZoneReference::surface;
  double clearance = 5.0;      ///< m, virtual zone = radius + clearance (surface)
  double R_d = 15.0;           ///< m, virtual zone radius about the centre (centre)
  double sensor_range = 15.0;  ///< m, G2 detection range to the estimated surface
  double margin = 0.0;         ///< rad, added to the cone half-angle
  /// rad, c_r_latch_max_turn_deg: a latched c_r whose tangent turns the
  /// tested velocity further gives way (infinite at 180 deg: always kept).
  double latch_max_turn = std::numeric_limits<double>::infinity();

  static PredictionSettings from(const StarlingParams& p, double sensor_range);
  /// Radius (m) of the virtual zone of an obstacle of estimated radius r.
  double zone_radius(double r) const { return zone_reference == ZoneReference::surface ? r + clearance : R_d; }
};

/// Collision-cone half-angle Delta phi = arctan(SA / UA) = arcsin(SA / US) (17),
/// rad, for US > SA > 0 (US: distance to the centre, SA: tangent-circle radius).
double cone_half_angle(double us, double sa);

/// Outcome of the cone test (16)-(17) against one obstacle.
struct ConeTest {
  bool in_range = false;       ///< the prediction runs for it (also the `near` of lof_scope)
  bool predicted = false;      ///< the tested velocity lies in the collision cone
  double chi = 0.0;            ///< rad, bearing of the estimated centre (window centre, A10)
  double half_angle = 0.0;     ///< rad, Delta phi plus margin (pi/2 inside, with escape)
  double delta = 0.0;          ///< rad, wrap(direction of tested velocity - chi)
  Vec2 tested = Vec2::Zero();  ///< m/s, own (heading) or relative (relative_velocity) horizontal velocity
};

/// Runs the prediction for one obstacle from horizontal UAV position and
/// velocity (m, m/s). G1 (scope): runs when US <= virtual zone radius, cone
/// tangent to the obstacle itself. G2 (virtual_zone): runs while the
/// estimated surface is within the sensor range, cone tangent to the virtual
/// zone. Inside the tangent circle: half-angle pi/2 (escape) or no prediction.
ConeTest test_collision_cone(const PredictionSettings& s, const Vec2& position, const Vec2& velocity,
                             const ObstacleEstimate& obstacle);

/// c_r of eq. (5) in our CCW frame: +1 = counter-clockwise (turn left), -1 = clockwise.
/// nearest: +1 if delta >= 0 (heading left of the centre line: the left tangent is nearer).
int rotation_direction(RotationPolicy policy, double delta);

/// Obstacle term f_obs of eq. (22) for target heading theta (rad), before gamma:
///   unit:     c5 e(theta)
///   velocity: c5 (|v| e(theta) - v), v the own horizontal velocity (frame ground)
///             or the velocity relative to the obstacle (frame obstacle);
/// negated for evasion_direction away (A8). m/s^2; horizontal.
Vec3 evasion_force(const StarlingParams& p, double theta, const Vec2& own_velocity, const Vec2& relative_velocity);

/// The evasion pattern for one UAV over all its perceived obstacles.
struct EvasionOutcome {
  bool near = false;       ///< some obstacle is in prediction range
  bool gamma = false;      ///< a collision is predicted with at least one obstacle
  int obstacle = -1;       ///< index (in the estimate span) of the obstacle steered around, -1 if none
  int c_r = 0;             ///< rotation direction used, 0 if none
  double theta = 0.0;      ///< rad, target heading chi + c_r Delta phi (6)
  Vec3 force = Vec3::Zero();  ///< f_obs = gamma c5 ..., m/s^2
};

/// Predicts against every obstacle; steers around the predicted one nearest
/// to its surface (distance - radius; ties by track id). `latch` may be null
/// (no latching); otherwise c_r is latched per predicted obstacle.
EvasionOutcome evasion_pattern(const StarlingParams& p, const PredictionSettings& s, const SelfState& self,
                               std::span<const ObstacleEstimate> obstacles, RotationLatch* latch);

}  // namespace starling
