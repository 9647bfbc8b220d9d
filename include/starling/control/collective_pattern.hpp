#pragma once
// Collective pattern of the starling controller (SPEC.md §3.1-§3.3): the
// neighbour set (1), position coordination (3) and velocity alignment (4).
// Pure functions of the inputs; no allocation.

#include <span>

#include "starling/control/controller.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

/// Radial gain g(r) of eq. (3) for centre distance r > 0 (m) and spacing d (m).
/// Positive = attraction toward the neighbour, negative = repulsion.
///   scaled:    d/r - (d/r)^3      (dimensionless, zero at r = d; A2 default)
///   raw:       1/r - 1/r^3        (as printed, zero at r = 1 m)
///   per_metre: 1/r - d^2/r^3      (1/m, = scaled / d)
double position_gain(double r, double d, PositionForm form);

/// True if neighbour j is in the neighbour set (1) of UAV i: 3-D distance <= R.
inline bool in_neighbour_set(const Vec3& qi, const Vec3& qj, double R) { return (qj - qi).squaredNorm() <= R * R; }

/// f_pos of eq. (3): sum over the neighbours within R of g(r_ij) times n_ij
/// (unit, A1 default) or times q_j - q_i (offset). A neighbour at the same
/// position (r below 1e-9 m) has no direction and is skipped. `part` keeps
/// every neighbour (both), only those closer than d (repulsion, g <= 0) or
/// only those farther than d (attraction, g > 0).
enum class PositionPart { both, repulsion, attraction };
Vec3 position_force(const Vec3& qi, std::span<const NeighbourBroadcast> neighbours, double R, double d,
                    PositionForm form, PositionDirection direction, PositionPart part = PositionPart::both);

/// f_vel of eq. (4): sum over the neighbours within R of p_i - p_j, divided by
/// their number if `normalise` (A3). Zero without neighbours. m/s.
Vec3 alignment_error(const Vec3& qi, const Vec3& pi, std::span<const NeighbourBroadcast> neighbours, double R,
                     bool normalise);

}  // namespace starling
