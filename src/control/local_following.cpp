// Local-following pattern, docs/SPEC.md §3; A-labels are the ambiguities of SPEC.md §10.
#include "starling/control/local_following.hpp"

#include <cmath>

#include "starling/control/collective_pattern.hpp"

namespace starling {

Vec3 unit_or_zero(const Vec3& p) {
  const double n = p.norm();
  return n > 1e-12 ? Vec3(p / n) : Vec3::Zero();
}

double evaluation_index(double r, const Vec3& ui, const Vec3& uj, double c1, double c2, IndexForm form) {
  const double closeness = c1 / r;
  switch (form) {
    case IndexForm::norm:
      return closeness + c2 * (ui - uj).norm();
    case IndexForm::one_minus_cos:
      return closeness + c2 * (1.0 - ui.dot(uj));
    case IndexForm::minus_dot:
      return closeness - c2 * ui.dot(uj);
  }
  return closeness;
}

double following_threshold(double phi, double alpha, ThresholdForm form) {
  switch (form) {
    case ThresholdForm::exp_neg:
      return std::exp(-alpha * phi);
    case ThresholdForm::exp_pos:
      return std::exp(alpha * phi);
    case ThresholdForm::exp_one_minus:
      return std::exp(alpha * (1.0 - phi));
  }
  return 1.0;
}

LeaderChoice choose_local_leader(const SelfState& self, std::span<const NeighbourBroadcast> neighbours,
                                 const StarlingParams& p, bool evading_only) {
  // One pass for phi_i (12) and the index C_ij, so each neighbour's unit
  // velocity is computed once. phi_i's set is in_neighbour_set's (r^2 <= R^2)
  // and the candidates' r <= R, as they were in two passes: the two tests can
  // disagree in the last bit.
  LeaderChoice c;
  const Vec3 ui = unit_or_zero(self.p);
  Vec3 sum = p.local_order_includes_self ? ui : Vec3::Zero();
  int count = 0;
  for (std::size_t k = 0; k < neighbours.size(); ++k) {
    const NeighbourBroadcast& n = neighbours[k];
    const bool in_set = in_neighbour_set(self.q, n.q, p.R);
    const double r = (n.q - self.q).norm();
    const bool candidate = !(evading_only && n.mode != Mode::evasion) && r <= p.R && r >= 1e-9;
    if (!in_set && !candidate) continue;
    const Vec3 uj = unit_or_zero(n.p);
    if (in_set) {
      sum += uj;
      ++count;
    }
    if (!candidate) continue;
    const double index = evaluation_index(r, ui, uj, p.c1, p.c2, p.index_form);
    // Strictly greater: with neighbours sorted by id the smallest id wins ties.
    if (c.neighbour < 0 || index > c.index) {
      c.neighbour = static_cast<int>(k);
      c.index = index;
    }
  }
  // The printed denominator is N_i + 1 in both readings of A6.
  c.phi = sum.norm() / static_cast<double>(count + 1);
  c.threshold = following_threshold(c.phi, p.alpha, p.threshold_form);
  if (c.neighbour >= 0 && c.index < c.threshold) c.neighbour = -1;  // trigger is max C_ij >= C*
  return c;
}

}  // namespace starling
