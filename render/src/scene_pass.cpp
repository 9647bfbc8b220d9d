#include "scene_pass.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <GL/gl.h>

#include "gl_shapes.hpp"
#include "starling/render/palette.hpp"

namespace starling::render {

namespace {

constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kMinUavPixels = 16.0;     // span on screen at least this, px
constexpr double kMinLeaderPixels = 14.0;  // diamond width at least this, px

void colour(Colour c, float alpha = 1.0f) { glColor4f(c.r, c.g, c.b, alpha); }

/// What of the ground is drawn: an axis-aligned rectangle covering what the
/// camera sees of the plane z = 0, and where fog fades everything to the sky
/// colour (perspective only; fully fogged ground looks like the sky, so
/// nothing farther than fog_end needs drawing).
struct GroundArea {
  Vec2 lo = Vec2::Zero(), hi = Vec2::Zero();  // m
  double fog_start = 0.0, fog_end = 0.0;      // m from the eye
};

GroundArea ground_area(const CameraView& v) {
  GroundArea g;
  const Vec3 f = (v.target - v.eye).normalized();
  const Eigen::Matrix4d view = v.view_matrix();
  const Vec3 right = view.block<1, 3>(0, 0).transpose(), up = view.block<1, 3>(1, 0).transpose();
  const double aspect = static_cast<double>(v.width) / v.height;
  std::vector<Vec2> points;
  if (v.orthographic) {
    for (double a : {-1.0, 1.0})
      for (double b : {-1.0, 1.0})
        points.push_back((v.eye + a * v.half_height * aspect * right + b * v.half_height * up).head<2>());
  } else {
    const double d = (v.target - v.eye).norm();
    g.fog_start = std::max(3.0 * d, 250.0);
    g.fog_end = g.fog_start + 1500.0;
    const double reach = g.fog_end;
    const Vec2 foot = v.eye.head<2>();
    points.push_back(foot);
    const double ty = std::tan(0.5 * v.fov_y_deg * kPi / 180.0), tx = ty * aspect;
    // Rays through a 5 x 5 lattice of the screen, cut at the ground or at `reach`.
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        const Vec3 dir = f + (0.5 * i * tx) * right + (0.5 * j * ty) * up;
        Vec2 p;
        if (dir.z() < -1e-9 && v.eye.z() > 0.0) {
          p = (v.eye - (v.eye.z() / dir.z()) * dir).head<2>();
        } else {
          const Vec2 h = dir.head<2>();
          p = h.norm() > 1e-12 ? Vec2(foot + reach * h.normalized()) : foot;
        }
        if ((p - foot).norm() > reach) p = foot + reach * (p - foot).normalized();
        points.push_back(p);
      }
  }
  g.lo = g.hi = points.front();
  for (const Vec2& p : points) {
    g.lo = g.lo.cwiseMin(p);
    g.hi = g.hi.cwiseMax(p);
  }
  const Vec2 margin = 0.1 * (g.hi - g.lo) + Vec2::Constant(1.0);  // the lattice may miss a bulge of the reach circle
  g.lo -= margin;
  g.hi += margin;
  return g;
}

void setup_lighting() {
  const GLfloat ambient[4] = {kAmbient, kAmbient, kAmbient, 1.0f};
  const GLfloat diffuse[4] = {kDiffuse, kDiffuse, kDiffuse, 1.0f};
  const GLfloat none[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  // A w = 0 position is a direction; it is transformed by the view matrix loaded now.
  const GLfloat direction[4] = {static_cast<GLfloat>(kLightDirection.x()), static_cast<GLfloat>(kLightDirection.y()),
                                static_cast<GLfloat>(kLightDirection.z()), 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // thin wings are lit from both sides
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);  // meshes are scaled non-uniformly
}

void draw_ground(const GroundArea& g, double spacing, int ss) {
  glDisable(GL_LIGHTING);
  // Fog is computed per vertex, so the ground is cut into tiles: one far corner
  // of a huge polygon would otherwise fog its near pixels. Tiles and lines snap
  // to the major grid so nothing crawls as the camera moves.
  constexpr double kTile = 100.0;
  const double major = 10.0 * spacing;
  const double step = std::max(kTile, major);
  const double x0 = std::floor(g.lo.x() / step) * step, x1 = std::ceil(g.hi.x() / step) * step;
  const double y0 = std::floor(g.lo.y() / step) * step, y1 = std::ceil(g.hi.y() / step) * step;
  const long nx = std::lround((x1 - x0) / step), ny = std::lround((y1 - y0) / step);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);  // the grid lines, at the same height, win the depth test
  colour(kGround);
  glBegin(GL_QUADS);
  for (long i = 0; i < nx; ++i)
    for (long j = 0; j < ny; ++j) {
      const double x = x0 + static_cast<double>(i) * step, y = y0 + static_cast<double>(j) * step;
      glVertex3d(x, y, 0.0);
      glVertex3d(x + step, y, 0.0);
      glVertex3d(x + step, y + step, 0.0);
      glVertex3d(x, y + step, 0.0);
    }
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Grid lines, cut into pieces of one tile. Minor lines are one supersampled
  // pixel wide (llvmpipe's fast path for lines), major ones wider.
  for (int pass = 0; pass < 2; ++pass) {
    const bool majors = pass == 1;
    const double s = majors ? major : spacing;
    glLineWidth(majors ? 1.5f * static_cast<float>(ss) : 1.0f);
    colour(majors ? kGridMajor : kGridMinor);
    glBegin(GL_LINES);
    const long first_x = std::lround(std::ceil(x0 / s)), last_x = std::lround(std::floor(x1 / s));
    const long first_y = std::lround(std::ceil(y0 / s)), last_y = std::lround(std::floor(y1 / s));
    for (long k = first_x; k <= last_x; ++k) {
      if (!majors && k % 10 == 0) continue;  // drawn by the major pass
      const double x = static_cast<double>(k) * s;
      for (long j = 0; j < ny; ++j) {
        glVertex3d(x, y0 + static_cast<double>(j) * step, 0.0);
        glVertex3d(x, y0 + static_cast<double>(j + 1) * step, 0.0);
      }
    }
    for (long k = first_y; k <= last_y; ++k) {
      if (!majors && k % 10 == 0) continue;
      const double y = static_cast<double>(k) * s;
      for (long i = 0; i < nx; ++i) {
        glVertex3d(x0 + static_cast<double>(i) * step, y, 0.0);
        glVertex3d(x0 + static_cast<double>(i + 1) * step, y, 0.0);
      }
    }
    glEnd();
  }
}

/// Distance from the eye to the nearest point of an obstacle's bounding box, m.
double eye_distance(const ObstacleView& o, const Vec3& eye) {
  Vec3 lo, hi;
  obstacle_bounds(o, lo, hi);
  return (eye.cwiseMax(lo).cwiseMin(hi) - eye).norm();
}

void draw_obstacles(const SceneSnapshot& s, const CameraView& v, const SceneMeshes& m) {
  // Near to far, so the depth test rejects hidden fragments before they are shaded.
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(s.obstacles.size());
  for (std::size_t k = 0; k < s.obstacles.size(); ++k) order.emplace_back(eye_distance(s.obstacles[k], v.eye), k);
  std::sort(order.begin(), order.end());
  // Seen from above, what lies under the opaque ground is never visible.
  const double ground = s.ground.value_or(0.0);
  const double floor = v.eye.z() > ground ? ground : -1e300;
  for (const auto& [distance, k] : order) {
    const ObstacleView& o = s.obstacles[k];
    colour(o.moving ? kThreat : kObstacle);
    glPushMatrix();
    switch (o.shape) {
      case ShapeType::cylinder: {
        const double bottom = std::max(o.z_min, floor);
        if (bottom >= o.z_max) break;
        glTranslated(o.center.x(), o.center.y(), bottom);
        glScaled(o.radius, o.radius, o.z_max - bottom);
        draw_triangles(m.cylinder);
        break;
      }
      case ShapeType::sphere:
        glTranslated(o.center.x(), o.center.y(), o.center.z());
        glScaled(o.radius, o.radius, o.radius);
        draw_triangles(m.sphere);
        break;
      case ShapeType::box:
        glTranslated(o.center.x(), o.center.y(), o.center.z());
        glScaled(o.size.x(), o.size.y(), o.size.z());
        draw_triangles(m.cube);
        break;
      case ShapeType::mesh:
        glTranslated(o.center.x(), o.center.y(), o.center.z());
        draw_triangles(flat_shaded(o.mesh->vertices, o.mesh->triangles));
        break;
    }
    glPopMatrix();
  }
}

/// Scale that makes something of `size` metres at p at least `pixels` px on screen.
double visible_scale(const CameraView& v, const Vec3& p, double size, double pixels) {
  return std::max(1.0, pixels * v.metres_per_pixel(p) / size);
}

void draw_uavs(const SceneSnapshot& s, const CameraView& v, const SceneMeshes& m) {
  for (const UavView& u : s.uavs) {
    colour(mode_colour(u.mode));
    const double gamma = std::atan2(u.hdot, u.V);  // flight-path angle, nose up positive
    const double k = visible_scale(v, u.position, m.uav.span, kMinUavPixels);
    glPushMatrix();
    glTranslated(u.position.x(), u.position.y(), u.position.z());
    glRotated(u.psi * kRadToDeg, 0.0, 0.0, 1.0);
    glRotated(-gamma * kRadToDeg, 0.0, 1.0, 0.0);  // body y is left: a negative turn about it lifts the nose
    glScaled(k, k, k);
    draw_triangles(m.uav);
    glPopMatrix();
  }
}

double leader_radius(const CameraView& v, const Vec3& p) {
  return 0.8 * visible_scale(v, p, 1.6, kMinLeaderPixels);
}

void draw_leader(const SceneSnapshot& s, const CameraView& v, const SceneMeshes& m) {
  if (!s.leader) return;
  const Vec3& p = *s.leader;
  const double r = leader_radius(v, p);
  colour(kLeader);
  glPushMatrix();
  glTranslated(p.x(), p.y(), p.z());
  glScaled(r, r, 1.4 * r);
  draw_triangles(m.octahedron);
  glPopMatrix();
}

void draw_translucent(const SceneSnapshot& s, int ss) {
  glDisable(GL_LIGHTING);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);

  // Trails: oldest point transparent, fading in towards the UAV.
  glLineWidth(2.0f * static_cast<float>(ss));
  for (std::size_t i = 0; i < s.uavs.size() && i < s.trails.size(); ++i) {
    const auto& trail = s.trails[i];
    if (trail.empty()) continue;
    const Colour c = mode_colour(s.uavs[i].mode);
    glBegin(GL_LINE_STRIP);
    const double n = static_cast<double>(trail.size());
    for (std::size_t k = 0; k < trail.size(); ++k) {
      colour(c, static_cast<float>(0.8 * static_cast<double>(k) / n));
      glVertex3d(trail[k].x(), trail[k].y(), trail[k].z());
    }
    colour(c, 0.8f);
    glVertex3d(s.uavs[i].position.x(), s.uavs[i].position.y(), s.uavs[i].position.z());
    glEnd();
  }

  // The leader's drop line to the ground shows its altitude.
  if (s.leader) {
    glLineWidth(static_cast<float>(ss));
    colour(kLeader, 0.7f);
    glBegin(GL_LINES);
    glVertex3d(s.leader->x(), s.leader->y(), s.leader->z());
    glVertex3d(s.leader->x(), s.leader->y(), 0.0);
    glEnd();
  }

  // The watched UAV's rays: free ones faint, hits red.
  if (s.watched_uav >= 0 && static_cast<std::size_t>(s.watched_uav) < s.uavs.size() && !s.rays.empty()) {
    const Vec3& o = s.uavs[static_cast<std::size_t>(s.watched_uav)].position;
    for (int hits = 0; hits < 2; ++hits) {
      glLineWidth(static_cast<float>(ss) * (hits ? 1.5f : 1.0f));
      colour(hits ? kRayHit : kRayMiss, hits ? 1.0f : 0.25f);
      glBegin(GL_LINES);
      for (const RayView& r : s.rays) {
        if (r.hit != static_cast<bool>(hits)) continue;
        glVertex3d(o.x(), o.y(), o.z());
        glVertex3d(r.end.x(), r.end.y(), r.end.z());
      }
      glEnd();
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glPointSize(5.0f * static_cast<float>(ss));
    colour(kRayHit);
    glBegin(GL_POINTS);
    for (const RayView& r : s.rays)
      if (r.hit) glVertex3d(r.end.x(), r.end.y(), r.end.z());
    glEnd();
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
}

}  // namespace

double grid_spacing(const CameraView& view) {
  // Measured on the ground below what the camera looks at, not at the swarm's altitude.
  const double mpp = view.metres_per_pixel({view.target.x(), view.target.y(), 0.0});
  double s = 1.0;
  while (s < 1000.0 && s / mpp < 16.0) s *= 10.0;
  return s;
}

void draw_scene(const SceneSnapshot& scene, const CameraView& view, const SceneMeshes& meshes, int ss) {
  glViewport(0, 0, view.width * ss, view.height * ss);
  glClearColor(kSky.r, kSky.g, kSky.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glShadeModel(GL_SMOOTH);

  const Eigen::Matrix4d projection = view.projection_matrix();
  const Eigen::Matrix4d modelview = view.view_matrix();
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection.data());  // Eigen is column-major, as GL expects
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(modelview.data());
  setup_lighting();

  const double spacing = grid_spacing(view);
  const GroundArea ground = ground_area(view);
  if (view.orthographic) {
    glDisable(GL_FOG);
  } else {
    const GLfloat sky[4] = {kSky.r, kSky.g, kSky.b, 1.0f};
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, sky);
    glFogf(GL_FOG_START, static_cast<float>(ground.fog_start));
    glFogf(GL_FOG_END, static_cast<float>(ground.fog_end));
  }

  // Opaque geometry roughly near to far: UAVs and leader, obstacles, then the ground.
  glEnable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  draw_uavs(scene, view, meshes);
  draw_leader(scene, view, meshes);
  // Obstacles are closed and wound counter-clockwise outside: their back faces never show.
  glEnable(GL_CULL_FACE);
  draw_obstacles(scene, view, meshes);
  glDisable(GL_CULL_FACE);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  // The scenario's ground plane where it has one, else the reference grid at h = 0.
  glPushMatrix();
  glTranslated(0.0, 0.0, scene.ground.value_or(0.0));
  draw_ground(ground, spacing, ss);
  glPopMatrix();

  draw_translucent(scene, ss);
}

}  // namespace starling::render
