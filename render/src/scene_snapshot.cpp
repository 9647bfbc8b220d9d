#include "starling/render/scene_snapshot.hpp"

namespace starling::render {

void obstacle_bounds(const ObstacleView& o, Vec3& lo, Vec3& hi) {
  switch (o.shape) {
    case ShapeType::cylinder:
      lo = {o.center.x() - o.radius, o.center.y() - o.radius, o.z_min};
      hi = {o.center.x() + o.radius, o.center.y() + o.radius, o.z_max};
      return;
    case ShapeType::sphere:
      lo = o.center - Vec3::Constant(o.radius);
      hi = o.center + Vec3::Constant(o.radius);
      return;
    case ShapeType::box:
      lo = o.center - 0.5 * o.size;
      hi = o.center + 0.5 * o.size;
      return;
    case ShapeType::mesh:
      lo = o.center + o.mesh->lo;
      hi = o.center + o.mesh->hi;
      return;
  }
  lo = hi = o.center;
}

}  // namespace starling::render
