#pragma once
// Cameras. A CameraSpec is what the user asks for (`--camera`); frame_camera()
// turns it into a concrete view for one snapshot. Views are pure functions of
// the snapshot (no smoothing state), so the same state always gives the same
// image, whether it comes from a live run or from recorded files.
//
//   chase        behind the swarm's mean horizontal velocity, 35 deg above,
//                looking at the centroid, far enough to keep every UAV (and the
//                leader) in view
//   orbit        the same fit, circling the centroid at 6 deg/s of simulated time
//   top          orthographic map view from above (x right, y up) fitting the
//                swarm, the leader and every obstacle
//   fixed:x,y,z  a camera standing at (x, y, z) m, looking at the centroid

#include <string>

#include <Eigen/Core>

#include "starling/common/math.hpp"
#include "starling/render/scene_snapshot.hpp"

namespace starling::render {

enum class CameraKind { chase, orbit, top, fixed };

struct CameraSpec {
  CameraKind kind = CameraKind::chase;
  Vec3 position = Vec3::Zero();  ///< m, fixed cameras only

  /// Parses "chase", "orbit", "top" or "fixed:x,y,z". Throws InputError naming the text.
  static CameraSpec parse(const std::string& text);
  std::string name() const;
};

/// A concrete camera for one frame.
struct CameraView {
  int width = 1280, height = 720;  ///< px, final image
  Vec3 eye = Vec3::Zero();         ///< m
  Vec3 target = Vec3::UnitX();     ///< m, looked-at point
  Vec3 up = Vec3::UnitZ();
  bool orthographic = false;
  double fov_y_deg = 45.0;         ///< perspective: vertical field of view
  double half_height = 50.0;       ///< orthographic: half the view height, m
  double near_plane = 0.5;         ///< m
  double far_plane = 5000.0;       ///< m

  Eigen::Matrix4d view_matrix() const;        ///< world -> eye (OpenGL convention)
  Eigen::Matrix4d projection_matrix() const;  ///< eye -> clip
  /// Pixel coordinates of a world point: x right, y down from the top-left
  /// corner (pixel centres at +0.5), z the window depth in [0, 1].
  Vec3 project(const Vec3& p) const;
  /// World size of one pixel at point p (m/px).
  double metres_per_pixel(const Vec3& p) const;
};

/// The view of `spec` for this snapshot at this image size.
CameraView frame_camera(const CameraSpec& spec, const SceneSnapshot& scene, int width, int height);

}  // namespace starling::render
