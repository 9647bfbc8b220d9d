#pragma once
// Building blocks of Olfati-Saber (2006) flocking (SPEC.md §5.1): the sigma-norm,
// the bump function rho_h, sigma_1, the action function phi and the pairwise
// actions phi_alpha (alpha-lattice) and phi_beta (obstacle repulsion).
// Distances in m, sigma-norms in m (for eps in 1/m), all pure functions.

#include <cmath>

#include "starling/common/math.hpp"

namespace starling::os {

/// Sigma-norm |z|_sigma = (sqrt(1 + eps |z|^2) - 1) / eps of a distance |z| (m), eps > 0.
inline double sigma_norm(double z, double eps) { return (std::sqrt(1.0 + eps * z * z) - 1.0) / eps; }
inline double sigma_norm(const Vec3& z, double eps) { return (std::sqrt(1.0 + eps * z.squaredNorm()) - 1.0) / eps; }

/// Gradient of the sigma-norm: sigma_eps(z) = z / sqrt(1 + eps |z|^2).
inline Vec3 sigma_gradient(const Vec3& z, double eps) { return z / std::sqrt(1.0 + eps * z.squaredNorm()); }

/// Bump function rho_h(z), h in (0, 1): 1 on [0, h), a half cosine down to 0 on [h, 1], 0 elsewhere.
inline double bump(double z, double h) {
  if (z >= 0.0 && z < h) return 1.0;
  if (z >= h && z <= 1.0) return 0.5 * (1.0 + std::cos(kPi * (z - h) / (1.0 - h)));
  return 0.0;
}

/// sigma_1(z) = z / sqrt(1 + z^2), scalar and vector forms.
inline double sigma_1(double z) { return z / std::sqrt(1.0 + z * z); }
inline Vec3 sigma_1(const Vec3& z) { return z / std::sqrt(1.0 + z.squaredNorm()); }

/// Action function phi(z) = ((a + b) sigma_1(z + c) + (a - b)) / 2, c = |a - b| / sqrt(4ab), 0 < a <= b.
inline double action(double z, double a, double b) {
  const double c = std::fabs(a - b) / std::sqrt(4.0 * a * b);
  return 0.5 * ((a + b) * sigma_1(z + c) + (a - b));
}

/// Parameters of the pairwise actions, with the sigma-norms precomputed.
struct ActionParams {
  double eps = 0.1;
  double a = 5.0, b = 5.0;
  double h_alpha = 0.2, h_beta = 0.9;
  double r_alpha = 0.0;  ///< |r|_sigma, interaction range of the lattice
  double d_alpha = 0.0;  ///< |d|_sigma, lattice spacing
  double d_beta = 0.0;   ///< |d'|_sigma, obstacle spacing

  /// From the distances (m) d (spacing), r (range) and d' (obstacle spacing).
  static ActionParams make(double eps, double a, double b, double h_alpha, double h_beta, double d, double r,
                           double d_obs) {
    ActionParams p{eps, a, b, h_alpha, h_beta, 0.0, 0.0, 0.0};
    p.r_alpha = sigma_norm(r, eps);
    p.d_alpha = sigma_norm(d, eps);
    p.d_beta = sigma_norm(d_obs, eps);
    return p;
  }
};

/// phi_alpha(z) = rho_{h_alpha}(z / r_alpha) phi(z - d_alpha), z a sigma-norm distance.
inline double phi_alpha(double z, const ActionParams& p) { return bump(z / p.r_alpha, p.h_alpha) * action(z - p.d_alpha, p.a, p.b); }

/// phi_beta(z) = rho_{h_beta}(z / d_beta) (sigma_1(z - d_beta) - 1): repulsive (<= 0), 0 for z >= d_beta.
inline double phi_beta(double z, const ActionParams& p) { return bump(z / p.d_beta, p.h_beta) * (sigma_1(z - p.d_beta) - 1.0); }

}  // namespace starling::os
