#pragma once
// Ray-cast range sensor (docs/MODEL.md, Sensing). Casts the ray fan in the
// Bullet world and returns what a real range sensor returns: per ray a range
// or no return, with the configured noise and dropout. The identity of what a
// ray struck stays in the world.

#include <cstdint>
#include <limits>
#include <vector>

#include "starling/sensing/ray_fan.hpp"
#include "starling/sensing/sensor_config.hpp"
#include "starling/world/collision_world.hpp"

namespace starling {

/// Range of a ray that returned nothing.
inline constexpr double kNoReturn = std::numeric_limits<double>::infinity();

/// One scan of the fan, as the sensor delivers it.
struct SensorReading {
  double time = 0.0;          ///< s, when the scan was taken
  Vec3 origin = Vec3::Zero(); ///< m, sensor position at the scan
  double heading = 0.0;       ///< rad, UAV heading at the scan (the fan's frame)
  std::vector<double> ranges; ///< m per ray, fan order (RayFan); kNoReturn for no return
};

/// Where a scan's random draws come from: (scenario seed, UAV, step).
struct ScanKey {
  std::uint64_t seed = 0;
  std::uint64_t uav = 0;
  std::uint64_t step = 0;
};

/// Per-scan counts for the run summary.
struct ScanCounts {
  std::int64_t returns = 0;  ///< rays that returned a range
  std::int64_t dropped = 0;  ///< rays that struck a surface but were lost to dropout
};

class RangeSensor {
 public:
  explicit RangeSensor(const SensorConfig& config);

  const RayFan& fan() const { return fan_; }

  /// Scans from `position` at heading `psi` at time t. Rays are tested only
  /// against obstacles the broadphase finds within range, and only rays whose
  /// azimuth falls in some candidate's horizontal bounding circle are cast;
  /// with no obstacle nearby no ray is cast at all. `candidates` is
  /// caller-owned scratch. Thread-safe.
  ScanCounts scan(const CollisionWorld& world, const Vec3& position, double psi, double t, const ScanKey& key,
                  std::vector<int>& candidates, SensorReading& out) const;

  /// The same scan with the struck obstacle of each ray (-1 for none), for
  /// tests and the renderer; perception never sees these ids.
  ScanCounts scan_labelled(const CollisionWorld& world, const Vec3& position, double psi, double t, const ScanKey& key,
                           std::vector<int>& candidates, SensorReading& out, std::vector<int>* struck) const;

 private:
  SensorConfig config_;
  RayFan fan_;
};

}  // namespace starling
