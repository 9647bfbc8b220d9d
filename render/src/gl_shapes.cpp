#include "gl_shapes.hpp"

#include <array>
#include <cmath>

#include <GL/gl.h>

#include "starling/common/math.hpp"

namespace starling::render {

namespace {

using P = std::array<float, 3>;

void vertex(TriangleMesh& m, const P& p, const P& n) {
  m.positions.insert(m.positions.end(), p.begin(), p.end());
  m.normals.insert(m.normals.end(), n.begin(), n.end());
}

/// A flat triangle (normal from its counter-clockwise winding).
void flat(TriangleMesh& m, const P& a, const P& b, const P& c) {
  const P e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  P n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (float& v : n) v /= len;
  vertex(m, a, n);
  vertex(m, b, n);
  vertex(m, c, n);
}

}  // namespace

TriangleMesh unit_cylinder(int segments) {
  TriangleMesh m;
  for (int k = 0; k < segments; ++k) {
    const double a0 = 2.0 * kPi * k / segments, a1 = 2.0 * kPi * (k + 1) / segments;
    const float c0 = static_cast<float>(std::cos(a0)), s0 = static_cast<float>(std::sin(a0));
    const float c1 = static_cast<float>(std::cos(a1)), s1 = static_cast<float>(std::sin(a1));
    const P n0{c0, s0, 0}, n1{c1, s1, 0};
    // Side quad as two triangles with radial normals.
    vertex(m, {c0, s0, 0}, n0);
    vertex(m, {c1, s1, 0}, n1);
    vertex(m, {c1, s1, 1}, n1);
    vertex(m, {c0, s0, 0}, n0);
    vertex(m, {c1, s1, 1}, n1);
    vertex(m, {c0, s0, 1}, n0);
    flat(m, {0, 0, 1}, {c0, s0, 1}, {c1, s1, 1});
    flat(m, {0, 0, 0}, {c1, s1, 0}, {c0, s0, 0});
  }
  m.span = 2.0f;
  return m;
}

TriangleMesh unit_sphere(int rings, int segments) {
  TriangleMesh m;
  auto point = [&](int i, int k) -> P {
    const double th = kPi * i / rings - 0.5 * kPi, ph = 2.0 * kPi * k / segments;
    return {static_cast<float>(std::cos(th) * std::cos(ph)), static_cast<float>(std::cos(th) * std::sin(ph)),
            static_cast<float>(std::sin(th))};
  };
  for (int i = 0; i < rings; ++i)
    for (int k = 0; k < segments; ++k) {
      const P a = point(i, k), b = point(i, k + 1), c = point(i + 1, k + 1), d = point(i + 1, k);
      // On a unit sphere the position is the normal.
      if (i > 0) {
        vertex(m, a, a);
        vertex(m, b, b);
        vertex(m, c, c);
      }
      if (i < rings - 1) {
        vertex(m, a, a);
        vertex(m, c, c);
        vertex(m, d, d);
      }
    }
  m.span = 2.0f;
  return m;
}

TriangleMesh unit_cube() {
  TriangleMesh m;
  const float h = 0.5f;
  const P c[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    flat(m, c[f[0]], c[f[1]], c[f[2]]);
    flat(m, c[f[0]], c[f[2]], c[f[3]]);
  }
  m.span = 1.0f;
  return m;
}

TriangleMesh unit_octahedron() {
  TriangleMesh m;
  const P top{0, 0, 1}, bottom{0, 0, -1};
  const P ring[4] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  for (int k = 0; k < 4; ++k) {
    flat(m, ring[k], ring[(k + 1) % 4], top);
    flat(m, ring[(k + 1) % 4], ring[k], bottom);
  }
  m.span = 2.0f;
  return m;
}

void draw_triangles(const TriangleMesh& mesh) {
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, mesh.vertex_count());
}

}  // namespace starling::render
