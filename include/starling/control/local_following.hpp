#pragma once
// Local-following pattern of the starling controller (SPEC.md §3.4, eqs. 9-13):
// the evaluation index C_ij, the threshold C*, and the choice of the local
// leader l_i with the local order parameter phi_i. Pure functions; no allocation.

#include <span>

#include "starling/control/controller.hpp"
#include "starling/control/starling_params.hpp"

namespace starling {

/// p / |p|, or zero for a (near-)zero vector.
Vec3 unit_or_zero(const Vec3& p);

/// Evaluation index C_ij of eq. (9) for centre distance r > 0 (m) and unit
/// velocities ui, uj (A4):
///   norm:          c1/r + c2 |ui - uj|      (default; |ui - uj| = 2 sin(angle/2))
///   one_minus_cos: c1/r + c2 (1 - ui.uj)
///   minus_dot:     c1/r - c2 ui.uj
double evaluation_index(double r, const Vec3& ui, const Vec3& uj, double c1, double c2, IndexForm form);

/// Threshold C* of eq. (11) (A5): exp(-alpha phi), exp(alpha phi) or exp(alpha (1 - phi)).
double following_threshold(double phi, double alpha, ThresholdForm form);

/// Result of the leader choice (10). `neighbour` indexes the neighbour span, -1 if none.
struct LeaderChoice {
  int neighbour = -1;
  double index = 0.0;      ///< max C_ij over the candidates (0 without candidates)
  double threshold = 1.0;  ///< C*
  /// phi_i, the local order of eq. (12) over the neighbours within R (3-D):
  /// |u_i + sum_j u_j| / (N_i + 1) with self included (A6), else |sum_j u_j| / (N_i + 1)
  double phi = 1.0;
  bool found() const { return neighbour >= 0; }
};

/// l_i = argmax_j C_ij over the neighbours within R if max C_ij >= C*, else none.
/// Ties go to the smallest id (the span is sorted by id). With
/// `evading_only`, candidates are restricted to neighbours that broadcast
/// Mode::evasion (lof_scope evading_leader_only); phi_i still uses all neighbours.
LeaderChoice choose_local_leader(const SelfState& self, std::span<const NeighbourBroadcast> neighbours,
                                 const StarlingParams& p, bool evading_only);

}  // namespace starling
