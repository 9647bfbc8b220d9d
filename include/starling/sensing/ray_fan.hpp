#pragma once
// The geometry of the range sensor's ray fan (docs/MODEL.md, Sensing): rings
// of equal elevation, columns of equal azimuth, fixed in the heading frame.
// The range sensor casts it and perception reads it back, so both share it.

#include <cmath>
#include <cstddef>
#include <vector>

#include "starling/common/math.hpp"
#include "starling/sensing/sensor_config.hpp"

namespace starling {

class RayFan {
 public:
  struct Ray {
    double azimuth, elevation;              ///< rad, relative to the heading (CCW) and above the horizontal
    double cos_az, sin_az, cos_el, sin_el;  ///< computed once: a scan only rotates by the heading
    int ring, column;
    double tan_el;                          ///< computed once, for perception's vertical bounds
  };

  explicit RayFan(const SensorConfig& config);

  /// Ring-major: ray index = ring * columns() + column; columns ascend in azimuth.
  const std::vector<Ray>& rays() const { return rays_; }
  std::size_t size() const { return rays_.size(); }
  int rings() const { return rings_; }
  int columns() const { return columns_; }
  /// Whether the columns close around (a 360-degree field of view).
  bool wraps() const { return wraps_; }
  double azimuth_step() const { return azimuth_step_; }      ///< rad between columns
  double elevation_step() const { return elevation_step_; }  ///< rad between rings (0 with one ring)
  /// Unit direction of ray r in the world frame at heading psi.
  Vec3 direction(std::size_t r, double psi) const { return direction(r, std::cos(psi), std::sin(psi)); }
  /// The same from the heading's cosine and sine, computed once per scan.
  Vec3 direction(std::size_t r, double cos_psi, double sin_psi) const;
  /// Unit horizontal direction of ray r's column in the world frame.
  Vec2 horizontal_direction(std::size_t r, double cos_psi, double sin_psi) const;

 private:
  std::vector<Ray> rays_;
  int rings_ = 0, columns_ = 0;
  bool wraps_ = true;
  double azimuth_step_ = 0.0, elevation_step_ = 0.0;
};

}  // namespace starling
