#include "starling/world/collision_world.hpp"

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionShapes/btScaledBvhTriangleMeshShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <optional>

#include "world/collision_world_impl.hpp"
#include "world/surface_mesh.hpp"

static_assert(sizeof(btScalar) == sizeof(double),
              "Starling needs double-precision Bullet: build against pkg-config bullet-float64");

namespace starling {

using namespace world_internal;

namespace {

std::unique_ptr<btCollisionShape> make_shape(const ObstacleSpec& o, double inflate) {
  switch (o.shape) {
    case ShapeType::cylinder:
      return std::make_unique<btCylinderShapeZ>(
          btVector3(o.radius + inflate, o.radius + inflate, 0.5 * (o.z_max - o.z_min) + inflate));
    case ShapeType::sphere:
      return std::make_unique<btSphereShape>(o.radius + inflate);
    case ShapeType::box:
      return std::make_unique<btBoxShape>(to_bt(0.5 * o.size + Vec3::Constant(inflate)));
    case ShapeType::mesh:
      break;  // its triangles (make_triangle_mesh), never inflated
  }
  return nullptr;
}

/// The obstacle-frame triangles of a mesh obstacle, exact (no tessellation).
std::unique_ptr<btTriangleMesh> make_triangle_mesh(const MeshGeometry& g) {
  auto m = std::make_unique<btTriangleMesh>();
  for (int t = 0; t < g.triangle_count(); ++t) m->addTriangle(to_bt(g.vertex(t, 0)), to_bt(g.vertex(t, 1)), to_bt(g.vertex(t, 2)));
  return m;
}

}  // namespace


void world_internal::near_callback_of_overlapping_bounds(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                                                         const btDispatcherInfo& info) {
  const btBroadphaseProxy& a = *pair.m_pProxy0;
  const btBroadphaseProxy& b = *pair.m_pProxy1;
  if (TestAabbAgainstAabb2(a.m_aabbMin, a.m_aabbMax, b.m_aabbMin, b.m_aabbMax)) {
    btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
    return;
  }
  if (!pair.m_algorithm) return;
  thread_local btManifoldArray manifolds;
  manifolds.resize(0);
  pair.m_algorithm->getAllContactManifolds(manifolds);
  for (int k = 0; k < manifolds.size(); ++k) manifolds[k]->clearManifold();
}

CollisionWorld::CollisionWorld(const std::vector<ObstacleSpec>& obstacles, int uav_count, double body_radius,
                               double safety_margin, double ray_mesh_tolerance, std::optional<double> ground)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  // Objects enter the world in the first sync(), already at their places, and
  // pair up in the first contact pass (check_contacts ends the deferral).
  // Added at the origin, 10,000 identical boxes make a degenerate DBVT whose
  // insertions cost O(n) each (1.3 s for murmuration), and immediate pairing
  // would pair every proxy with all the others piled up there.
  w.broadphase.m_deferedcollide = true;
  // A UAV moves further in a step than the broadphase's 5-cm leaf margin, so
  // without prediction every UAV's leaf is taken out of the tree and put back
  // every step (murmuration: a fifth of the run). A leaf stretched two moves
  // ahead holds for a few steps. The wider leaves only add candidate pairs;
  // the near callback skips those whose bounds are apart, before the
  // narrowphase (outputs byte-identical).
  w.broadphase.setVelocityPrediction(2.0);
  w.dispatcher.setNearCallback(world_internal::near_callback_of_overlapping_bounds);
  w.specs = obstacles;
  w.uav_shape.setUnscaledRadius(body_radius);
  if (ray_mesh_tolerance > 0.0) {
    // The unit meshes are tessellated for the largest radius of their shape,
    // so every scaled copy keeps its chord error within the tolerance.
    double largest[3] = {0.0, 0.0, 0.0};
    for (const ObstacleSpec& o : obstacles) {
      if (o.shape == ShapeType::mesh) continue;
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
    if (obstacles[i].shape == ShapeType::mesh) {
      w.obj_triangles.push_back(make_triangle_mesh(*obstacles[i].mesh));
      w.obj_shapes.push_back(std::make_unique<btBvhTriangleMeshShape>(w.obj_triangles.back().get(), true));
      add(w.obj_shapes.back().get(), kGroupObstacle, 0, w.obstacle_objects);
      add(w.obj_shapes.back().get(), kGroupMeshZone, kGroupUavMargin, w.zone_objects);
      continue;
    }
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
  if (!w.obj_shapes.empty()) w.add_margin_spheres(uav_count, body_radius + safety_margin);
  if (ground) w.add_ground(*ground, static_cast<int>(obstacles.size()));
}

CollisionWorld::~CollisionWorld() = default;

int CollisionWorld::obstacle_count() const { return static_cast<int>(impl_->specs.size()); }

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
    if (!w.margin_objects.empty()) w.margin_objects[i]->setWorldTransform(tr);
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
  if (o.shape == ShapeType::mesh) {  // the circle about the footprint's bounding box
    const Vec3 mid = 0.5 * (o.mesh->lo + o.mesh->hi), half = 0.5 * (o.mesh->hi - o.mesh->lo);
    return {horizontal(impl_->centers[i] + mid), std::hypot(half.x(), half.y())};
  }
  const double r = o.shape == ShapeType::box ? std::hypot(0.5 * o.size.x(), 0.5 * o.size.y()) : o.radius;
  return {horizontal(impl_->centers[i]), r};
}

/// Nearest hit over the candidates of the ray ray_of(k) = (from, to), one per
/// candidate. The rays share their horizontal path and length, so their entry
/// fractions compare. Cull first: a ray that misses a candidate's bounding box
/// (or, for round shapes, its bounding circle or sphere) cannot hit it. The
/// survivors are cast nearest-entry first, and the walk stops at the first
/// bound entered beyond the best hit so far. Returns the fraction (1: none).
template <class RayOf>
double CollisionWorld::Impl::nearest_fraction(std::span<const int> candidates, RayOf ray_of, int& struck) const {
  const Impl& w = *this;
  thread_local std::vector<std::pair<double, int>> order;
  if (order.capacity() < w.specs.size()) order.reserve(w.specs.size());  // once per thread: no allocation per ray
  order.clear();
  for (int index : candidates) {
    const auto k = static_cast<std::size_t>(index);
    const auto [from, to] = ray_of(k);
    btScalar param = 1.0;
    btVector3 normal;
    if (!btRayAabb(to_bt(from), to_bt(to), w.aabb_min[k], w.aabb_max[k], param, normal)) continue;
    if (!w.may_hit(k, from, to)) continue;
    order.emplace_back(param, index);
  }
  std::sort(order.begin(), order.end());
  double best_fraction = 1.0;
  struck = -1;
  for (const auto& [entry, index] : order) {
    if (entry > best_fraction) break;
    const auto k = static_cast<std::size_t>(index);
    const auto [from, to] = ray_of(k);
    const btVector3 a = to_bt(from), b = to_bt(to);
    btTransform from_tr, to_tr;
    from_tr.setIdentity();
    to_tr.setIdentity();
    from_tr.setOrigin(a);
    to_tr.setOrigin(b);
    const btCollisionObject* obj = w.obstacle_objects[k].get();
    btCollisionWorld::ClosestRayResultCallback cb(a, b);
    // Only outward faces count, so a ray starting inside an obstacle sees
    // nothing, as with the exact convex shapes. Otherwise it hits the far
    // wall from within and the circle fit of those hits is garbage. Not for
    // OBJ meshes: their winding is the file's, and a lone wall has two sides.
    if (w.specs[k].shape != ShapeType::mesh) cb.m_flags |= btTriangleRaycastCallback::kF_FilterBackfaces;
    btCollisionWorld::rayTestSingle(from_tr, to_tr, const_cast<btCollisionObject*>(obj), obj->getCollisionShape(),
                                    obj->getWorldTransform(), cb);
    if (cb.hasHit() && cb.m_closestHitFraction < best_fraction) {
      best_fraction = cb.m_closestHitFraction;
      struck = index;
    }
  }
  return best_fraction;
}

RayHit CollisionWorld::cast_ray(const Vec3& from, const Vec3& to, std::span<const int> candidates) const {
  RayHit best;
  const double fraction =
      impl_->nearest_fraction(candidates, [&](std::size_t) { return std::pair(from, to); }, best.obstacle);
  if (best.obstacle >= 0) {
    best.hit = true;
    best.point = from + fraction * (to - from);
    best.distance = fraction * (to - from).norm();
  }
  return best;
}

bool CollisionWorld::is_vertical_prism(int k) const {
  const ShapeType shape = impl_->specs[static_cast<std::size_t>(k)].shape;
  return shape == ShapeType::cylinder || shape == ShapeType::box;
}

VerticalExtent CollisionWorld::vertical_extent(int k) const {
  const auto i = static_cast<std::size_t>(k);
  return impl_->specs[i].vertical_extent_about(impl_->centers[i]);
}

RayHit CollisionWorld::cast_footprint(const Vec2& from, const Vec2& dir, double reach,
                                      std::span<const int> prisms) const {
  const Impl& w = *impl_;
  const Vec2 to = from + reach * dir;
  RayHit best;
  const double fraction = w.nearest_fraction(
      prisms,
      [&](std::size_t k) {
        const double z = w.centers[k].z();
        return std::pair(Vec3(from.x(), from.y(), z), Vec3(to.x(), to.y(), z));
      },
      best.obstacle);
  if (best.obstacle >= 0) {
    best.hit = true;
    best.distance = fraction * reach;
  }
  return best;
}

ContactReport CollisionWorld::check_contacts() {
  ContactReport report;
  check_contacts(report);
  return report;
}

void CollisionWorld::check_contacts(ContactReport& report) {
  Impl& w = *impl_;
  w.world.computeOverlappingPairs();
  // Everything is in place now: from here on a leaf that moves finds its new
  // pairs as it moves, instead of every pass colliding the whole tree with
  // itself. A pair whose bounds overlap is in the cache either way, and those
  // are the only pairs the near callback passes on, so contacts are the same.
  w.broadphase.m_deferedcollide = false;
  w.dispatcher.dispatchAllCollisionPairs(w.broadphase.getOverlappingPairCache(), w.world.getDispatchInfo(),
                                         &w.dispatcher);
  report.obstacle_pairs = report.uav_pairs = 0;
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
}

}  // namespace starling
