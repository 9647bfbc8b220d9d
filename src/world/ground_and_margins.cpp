#include "world/collision_world_impl.hpp"

namespace starling {

using namespace world_internal;

void CollisionWorld::Impl::add_margin_spheres(int uav_count, double radius) {
  margin_shape = std::make_unique<btSphereShape>(radius);
  for (int i = 0; i < uav_count; ++i) {
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(margin_shape.get());
    obj->setUserIndex(i);  // a UAV's: its contacts count for that UAV
    obj->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
    pending.push_back({obj.get(), kGroupUavMargin, kGroupMeshZone});
    margin_objects.push_back(std::move(obj));
  }
}

void CollisionWorld::Impl::add_ground(double height, int obstacle_count) {
  // The ground's zone is the plane itself: a UAV body touching it has crashed.
  ground = height;
  ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), height);
  ground_object = std::make_unique<btCollisionObject>();
  ground_object->setCollisionShape(ground_shape.get());
  ground_object->setUserIndex(obstacle_tag(obstacle_count));
  ground_object->setCollisionFlags(btCollisionObject::CF_STATIC_OBJECT);
  pending.push_back({ground_object.get(), kGroupZone, kGroupUav});
}

std::optional<double> CollisionWorld::ground_height() const { return impl_->ground; }

RayHit CollisionWorld::cast_ground(const Vec3& from, const Vec3& to) const {
  RayHit hit;
  if (!impl_->ground || to.z() >= from.z() || from.z() < *impl_->ground || to.z() > *impl_->ground) return hit;
  const double fraction = (from.z() - *impl_->ground) / (from.z() - to.z());
  hit.hit = true;
  hit.point = from + fraction * (to - from);
  hit.point.z() = *impl_->ground;
  hit.distance = fraction * (to - from).norm();
  hit.obstacle = kGroundHit;
  return hit;
}

}  // namespace starling
