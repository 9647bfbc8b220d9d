#include "starling/sensing/ray_fan.hpp"

#include <algorithm>
#include <cmath>

namespace starling {

RayFan::RayFan(const SensorConfig& config) {
  // Columns sit on the 360-degree grid of azimuth_rays; a narrower field of
  // view keeps the columns within +-fov/2 of the heading, so narrowing it
  // removes rays without changing the resolution.
  const int n = config.azimuth_rays;
  azimuth_step_ = 2.0 * kPi / n;
  wraps_ = config.fov_deg >= 360.0;
  std::vector<double> azimuths;
  if (wraps_) {
    for (int k = 0; k < n; ++k) azimuths.push_back(2.0 * kPi * k / n);
  } else {
    const double half = 0.5 * config.fov_deg * kPi / 180.0 + 1e-12;
    for (int k = -n; k <= n; ++k) {
      const double a = 2.0 * kPi * k / n;
      if (std::fabs(a) <= half && (azimuths.empty() || a > azimuths.back() + 1e-12)) azimuths.push_back(a);
    }
  }
  const double spread = config.elevation_spread_deg * kPi / 180.0;
  rings_ = config.elevation_rays;
  columns_ = static_cast<int>(azimuths.size());
  elevation_step_ = rings_ > 1 ? spread / (rings_ - 1) : 0.0;
  for (int j = 0; j < rings_; ++j) {
    const double e = rings_ == 1 ? 0.0 : -0.5 * spread + spread * j / (rings_ - 1);
    for (int c = 0; c < columns_; ++c) {
      const double a = azimuths[static_cast<std::size_t>(c)];
      rays_.push_back({a, e, std::cos(a), std::sin(a), std::cos(e), std::sin(e), j, c, std::tan(e)});
    }
  }
}

Vec2 RayFan::horizontal_direction(std::size_t r, double cos_psi, double sin_psi) const {
  const Ray& d = rays_[r];
  return {d.cos_az * cos_psi - d.sin_az * sin_psi, d.sin_az * cos_psi + d.cos_az * sin_psi};
}

Vec3 RayFan::direction(std::size_t r, double cos_psi, double sin_psi) const {
  const Vec2 h = horizontal_direction(r, cos_psi, sin_psi);
  const Ray& d = rays_[r];
  return {d.cos_el * h.x(), d.cos_el * h.y(), d.sin_el};
}

}  // namespace starling
