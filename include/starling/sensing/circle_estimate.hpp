#pragma once
// A circle from one cluster's horizontal hit points (docs/MODEL.md, Sensing):
// the shape every obstacle estimate has.

#include <Eigen/Core>
#include <span>

#include "starling/common/math.hpp"

namespace starling {

struct CircleEstimate {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  bool fitted = false;  ///< from the circle fit, not an angular-extent formula
  /// m^2 per m^2 of range variance: the fitted centre's covariance when every
  /// hit is off the circle by an independent error of unit variance (zero for
  /// an extent circle, and unless asked for). Few hits on a short arc place
  /// the centre poorly, most of all along the bearing; hits all round place it
  /// to 2 / n.
  Eigen::Matrix2d center_spread = Eigen::Matrix2d::Zero();
};

/// Algebraic (Kasa) least-squares fit with `min_hits` (at least three) or more hits, accepted when
/// the hits lie on the circle within `fit_tolerance` (m) and the fit is well
/// conditioned. Otherwise an angular-extent circle seen from `viewpoint`:
/// with one or two hits, centred on the middle of their bearings (a round
/// obstacle seen from afar); with more (a shape that is not round: a wall, a
/// corner, two obstacles merged), anchored at the nearest hit and wide
/// enough to span every hit's bearing. `ray_spacing` is the azimuth step (rad).
/// A fit's `center_spread` is computed only `with_spread` (it costs a solve
/// per fit, and only a tracker under range noise reads it); else it is zero.
/// Three hits always lie on some circle: only a fourth tests that the
/// obstacle is round (`sensor.fit_min_hits`).
CircleEstimate estimate_circle(std::span<const Vec2> points, const Vec2& viewpoint, double ray_spacing,
                               double fit_tolerance, bool with_spread = false, int min_hits = 3);

/// A circle that holds every point (unfitted): centred on their bounding box,
/// through the farthest of them.
CircleEstimate enclosing_circle(std::span<const Vec2> points);

}  // namespace starling
