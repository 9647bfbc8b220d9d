#include "starling/world/collision_world.hpp"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btScaledBvhTriangleMeshShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>

#include "world/surface_mesh.hpp"

static_assert(sizeof(btScalar) == sizeof(double),
              "Starling needs double-precision Bullet: build against pkg-config bullet-float64");

namespace starling {

namespace {

// Collision filter groups. Physical obstacle shapes take part in no pair
// tests (they are ray targets only); zones are tested against UAV bodies.
constexpr int kGroupUav = 1 << 0;
constexpr int kGroupObstacle = 1 << 1;
constexpr int kGroupZone = 1 << 2;

// User index encoding: UAVs are >= 0, obstacle objects -(index + 1).
int obstacle_tag(int index) { return -(index + 1); }

btVector3 to_bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

std::unique_ptr<btCollisionShape> make_shape(const ObstacleSpec& o, double inflate) {
  switch (o.shape) {
    case ShapeType::cylinder:
      return std::make_unique<btCylinderShapeZ>(
          btVector3(o.radius + inflate, o.radius + inflate, 0.5 * (o.z_max - o.z_min) + inflate));
    case ShapeType::sphere:
      return std::make_unique<btSphereShape>(o.radius + inflate);
    case ShapeType::box:
      return std::make_unique<btBoxShape>(to_bt(0.5 * o.size + Vec3::Constant(inflate)));
  }
  return nullptr;
}

}  // namespace

struct CollisionWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};

  std::vector<ObstacleSpec> specs;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  // Ray targets when tessellated: one unit mesh per shape type, scaled per obstacle.
  std::vector<SurfaceMesh> unit_meshes;  // index = ShapeType
  std::vector<std::unique_ptr<btScaledBvhTriangleMeshShape>> scaled_meshes;
  std::vector<std::unique_ptr<btCollisionObject>> obstacle_objects;  // physical, index = obstacle
  std::vector<std::unique_ptr<btCollisionObject>> zone_objects;      // inflated, index = obstacle
  std::vector<btVector3> aabb_min, aabb_max;  // physical obstacles, refreshed by sync()
  std::vector<Vec3> centers;                  // of the obstacles at the synced time
  // Bullet's dynamic AABB tree over the obstacles alone: the sensor's
  // candidate query then never walks through the (many) UAV proxies that
  // share the world's broadphase. Leaf data = obstacle index.
  btDbvt obstacle_tree;
  std::vector<btDbvtNode*> obstacle_leaves;

  /// Conservative culling test of the segment against the bounding circle
  /// (cylinder, in the horizontal plane) or sphere; boxes rely on their AABB.
  bool may_hit(std::size_t k, const Vec3& from, const Vec3& to) const {
    const ObstacleSpec& o = specs[k];
    if (o.shape == ShapeType::box) return true;
    const bool planar = o.shape == ShapeType::cylinder;
    Vec3 d = to - from, c = centers[k] - from;
    if (planar) d.z() = c.z() = 0.0;
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp(c.dot(d) / len2, 0.0, 1.0) : 0.0;
    const double reach = o.radius + 1e-6 * (1.0 + o.radius);  // slack for the tessellation's rounding
    return (c - s * d).squaredNorm() <= reach * reach;
  }
  btSphereShape uav_shape{0.5};
  struct Pending {
    btCollisionObject* object;
    int group, mask;
  };
  std::vector<Pending> pending;  // created, not yet in the world (until the first sync)
  std::vector<std::unique_ptr<btCollisionObject>> uav_objects;

  ~Impl() {
    for (auto& o : uav_objects) world.removeCollisionObject(o.get());
    for (auto& o : zone_objects) world.removeCollisionObject(o.get());
    for (auto& o : obstacle_objects) world.removeCollisionObject(o.get());
  }
};

CollisionWorld::CollisionWorld(const std::vector<ObstacleSpec>& obstacles, int uav_count, double body_radius,
                               double safety_margin, double ray_mesh_tolerance)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  // Objects enter the world in the first sync(), already at their places.
  // Added at the origin, 10,000 identical boxes make a degenerate DBVT whose
  // insertions cost O(n) each (1.3 s for murmuration), and immediate pairing
  // would pair every proxy with all the others piled up there.
  w.broadphase.m_deferedcollide = true;
  w.specs = obstacles;
  w.uav_shape.setUnscaledRadius(body_radius);
  if (ray_mesh_tolerance > 0.0) {
    // The unit meshes are tessellated for the largest radius of their shape,
    // so every scaled copy keeps its chord error within the tolerance.
    double largest[3] = {0.0, 0.0, 0.0};
    for (const ObstacleSpec& o : obstacles) {
      auto& r = largest[static_cast<std::size_t>(o.shape)];
      r = std::max(r, o.radius);
    }
    for (ShapeType shape : {ShapeType::cylinder, ShapeType::sphere, ShapeType::box}) {
      const double r = largest[static_cast<std::size_t>(shape)];
      w.unit_meshes.push_back(make_unit_surface_mesh(shape, r > 0.0 ? circle_segments(r, ray_mesh_tolerance) : 16));
    }
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const int tag = obstacle_tag(static_cast<int>(i));
    const bool moving = obstacles[i].motion.type != MotionType::fixed;
    auto add = [&](btCollisionShape* shape, int group, int mask, std::vector<std::unique_ptr<btCollisionObject>>& into) {
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(shape);
      obj->setUserIndex(tag);
      // Kinematic objects live in the broadphase's dynamic tree, so moving them is cheap.
      obj->setCollisionFlags(moving ? btCollisionObject::CF_KINEMATIC_OBJECT : btCollisionObject::CF_STATIC_OBJECT);
      w.pending.push_back({obj.get(), group, mask});
      into.push_back(std::move(obj));
    };
    // Ray target: the tessellated surface, or the exact convex shape (tolerance 0).
    if (ray_mesh_tolerance > 0.0) {
      const SurfaceMesh& unit = w.unit_meshes[static_cast<std::size_t>(obstacles[i].shape)];
      w.scaled_meshes.push_back(std::make_unique<btScaledBvhTriangleMeshShape>(unit.shape.get(), surface_scale(obstacles[i])));
      add(w.scaled_meshes.back().get(), kGroupObstacle, 0, w.obstacle_objects);
    } else {
      w.shapes.push_back(make_shape(obstacles[i], 0.0));
      add(w.shapes.back().get(), kGroupObstacle, 0, w.obstacle_objects);
    }
    // Safety zone: always the exact convex shape, so contact checks are exact.
    w.shapes.push_back(make_shape(obstacles[i], safety_margin));
    add(w.shapes.back().get(), kGroupZone, kGroupUav, w.zone_objects);
  }
  for (int i = 0; i < uav_count; ++i) {
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(&w.uav_shape);
    obj->setUserIndex(i);
    obj->setCollisionFlags(btCollisionObject::CF_KINEMATIC_OBJECT);
    w.pending.push_back({obj.get(), kGroupUav, kGroupUav | kGroupZone});
    w.uav_objects.push_back(std::move(obj));
  }
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::sync(double t, std::span<const Vec3> uav_positions) {
  Impl& w = *impl_;
  assert(uav_positions.size() == w.uav_objects.size());
  btTransform tr;
  tr.setIdentity();
  w.aabb_min.resize(w.specs.size());
  w.aabb_max.resize(w.specs.size());
  w.centers.resize(w.specs.size());
  for (std::size_t i = 0; i < w.specs.size(); ++i) {
    w.centers[i] = w.specs[i].center_at(t);
    tr.setOrigin(to_bt(w.centers[i]));
    w.obstacle_objects[i]->setWorldTransform(tr);
    w.zone_objects[i]->setWorldTransform(tr);
    w.obstacle_objects[i]->getCollisionShape()->getAabb(tr, w.aabb_min[i], w.aabb_max[i]);
    btDbvtVolume volume = btDbvtVolume::FromMM(w.aabb_min[i], w.aabb_max[i]);
    if (w.obstacle_leaves.size() <= i)
      w.obstacle_leaves.push_back(w.obstacle_tree.insert(volume, reinterpret_cast<void*>(static_cast<std::intptr_t>(i))));
    else if (w.specs[i].motion.type != MotionType::fixed)
      w.obstacle_tree.update(w.obstacle_leaves[i], volume);
  }
  for (std::size_t i = 0; i < uav_positions.size(); ++i) {
    tr.setOrigin(to_bt(uav_positions[i]));
    w.uav_objects[i]->setWorldTransform(tr);
  }
  for (const Impl::Pending& p : w.pending) w.world.addCollisionObject(p.object, p.group, p.mask);
  w.pending.clear();
  w.world.updateAabbs();
}

void CollisionWorld::obstacles_near(const Vec3& p, double radius, std::vector<int>& out) const {
  struct Collect final : btDbvt::ICollide {
    std::vector<int>* out;
    void Process(const btDbvtNode* leaf) override {
      out->push_back(static_cast<int>(reinterpret_cast<std::intptr_t>(leaf->data)));
    }
  } collect;
  out.clear();
  collect.out = &out;
  const Vec3 r = Vec3::Constant(radius);
  const btDbvtVolume query = btDbvtVolume::FromMM(to_bt(p - r), to_bt(p + r));
  impl_->obstacle_tree.collideTV(impl_->obstacle_tree.m_root, query, collect);
  std::sort(out.begin(), out.end());  // canonical order, independent of the tree's layout
}

HorizontalBound CollisionWorld::horizontal_bound(int k) const {
  const auto i = static_cast<std::size_t>(k);
  const ObstacleSpec& o = impl_->specs[i];
  const double r = o.shape == ShapeType::box ? std::hypot(0.5 * o.size.x(), 0.5 * o.size.y()) : o.radius;
  return {horizontal(impl_->centers[i]), r};
}

RayHit CollisionWorld::cast_ray(const Vec3& from, const Vec3& to, std::span<const int> candidates) const {
  const Impl& w = *impl_;
  const btVector3 a = to_bt(from), b = to_bt(to);
  // Cull first: a ray that misses a candidate's bounding box (or, for round
  // shapes, its bounding circle or sphere) cannot hit it. The survivors are
  // cast nearest-entry first, and the walk stops at the first bound entered
  // beyond the best hit so far.
  thread_local std::vector<std::pair<double, int>> order;
  order.clear();
  for (int index : candidates) {
    const auto k = static_cast<std::size_t>(index);
    btScalar param = 1.0;
    btVector3 normal;
    if (!btRayAabb(a, b, w.aabb_min[k], w.aabb_max[k], param, normal)) continue;
    if (!w.may_hit(k, from, to)) continue;
    order.emplace_back(param, index);
  }
  std::sort(order.begin(), order.end());
  btTransform from_tr, to_tr;
  from_tr.setIdentity();
  to_tr.setIdentity();
  from_tr.setOrigin(a);
  to_tr.setOrigin(b);
  RayHit best;
  double best_fraction = 1.0;
  for (const auto& [entry, index] : order) {
    if (entry > best_fraction) break;
    const btCollisionObject* obj = w.obstacle_objects[static_cast<std::size_t>(index)].get();
    btCollisionWorld::ClosestRayResultCallback cb(a, b);
    // Only outward faces count, so a ray starting inside an obstacle sees
    // nothing, as with the exact convex shapes. Otherwise it hits the far
    // wall from within and the circle fit of those hits is garbage.
    cb.m_flags |= btTriangleRaycastCallback::kF_FilterBackfaces;
    btCollisionWorld::rayTestSingle(from_tr, to_tr, const_cast<btCollisionObject*>(obj), obj->getCollisionShape(),
                                    obj->getWorldTransform(), cb);
    if (cb.hasHit() && cb.m_closestHitFraction < best_fraction) {
      best_fraction = cb.m_closestHitFraction;
      best.hit = true;
      best.obstacle = index;
    }
  }
  if (best.hit) {
    best.point = from + best_fraction * (to - from);
    best.distance = best_fraction * (to - from).norm();
  }
  return best;
}

ContactReport CollisionWorld::check_contacts() {
  Impl& w = *impl_;
  w.world.computeOverlappingPairs();
  w.dispatcher.dispatchAllCollisionPairs(w.broadphase.getOverlappingPairCache(), w.world.getDispatchInfo(),
                                         &w.dispatcher);
  ContactReport report;
  report.in_zone.assign(w.uav_objects.size(), 0);
  const int manifolds = w.dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* pm = w.dispatcher.getManifoldByIndexInternal(m);
    bool penetrating = false;
    for (int c = 0; c < pm->getNumContacts(); ++c) penetrating = penetrating || pm->getContactPoint(c).getDistance() < 0.0;
    if (!penetrating) continue;
    const int a = pm->getBody0()->getUserIndex(), b = pm->getBody1()->getUserIndex();
    if (a >= 0 && b >= 0) {
      ++report.uav_pairs;
    } else {
      ++report.obstacle_pairs;
      report.in_zone[static_cast<std::size_t>(a >= 0 ? a : b)] = 1;
    }
  }
  return report;
}

}  // namespace starling
