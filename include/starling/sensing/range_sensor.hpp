#pragma once
// Ray-cast range sensor (docs/MODEL.md §4b). A fan of `azimuth_rays` x
// `elevation_rays` rays of length `range`, fixed in the UAV's heading frame.

#include <vector>

#include "starling/sensing/sensor_config.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

/// One ray of a reading: direction angles relative to the UAV and what it hit.
struct RayReading {
  double azimuth = 0.0;    ///< rad, relative to the heading, CCW
  double elevation = 0.0;  ///< rad, above the horizontal plane
  RayHit hit;
};

class RangeSensor {
 public:
  explicit RangeSensor(const SensorConfig& config);

  int ray_count() const { return static_cast<int>(directions_.size()); }

  /// Casts the fan from `position` at heading `psi`. Rays are tested only
  /// against obstacles the broadphase finds within range, and only rays whose
  /// azimuth falls in some candidate's horizontal bounding circle are cast;
  /// with no obstacle nearby no ray is cast at all. `out` gets one entry per
  /// ray, in fan order.
  /// `candidates` is caller-owned scratch. Thread-safe.
  void scan(const CollisionWorld& world, const Vec3& position, double psi, std::vector<int>& candidates,
            std::vector<RayReading>& out) const;

 private:
  struct Direction {
    double azimuth, elevation;
    double cos_az, sin_az, cos_el, sin_el;  // computed once: a scan only rotates by psi
  };
  SensorConfig config_;
  std::vector<Direction> directions_;
};

}  // namespace starling
