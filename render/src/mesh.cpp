#include "starling/render/mesh.hpp"

#include <cmath>
#include <system_error>

#include <tiny_obj_loader.h>

#include "starling/common/errors.hpp"

namespace starling::render {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what);
}

std::string first_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

}  // namespace

TriangleMesh load_obj_mesh(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    fail(file, "UAV mesh not found (the renderer needs the OBJ asset; set STARLING_ASSET_DIR if assets/ moved)");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config))
    fail(file, "not a readable Wavefront OBJ: " + first_line(reader.Error()));

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const std::size_t vertex_count = attrib.vertices.size() / 3;
  for (float c : attrib.vertices)
    if (!std::isfinite(c)) fail(file, "malformed OBJ: a vertex coordinate is not a finite number");

  TriangleMesh mesh;
  float y_min = 0.0f, y_max = 0.0f;
  bool any = false;
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (n != 3) fail(file, "malformed OBJ: face " + std::to_string(f + 1) + " of '" + shape.name + "' has " +
                                 std::to_string(n) + " vertices after triangulation");
      float p[3][3];
      for (std::size_t k = 0; k < 3; ++k) {
        const int index = shape.mesh.indices[offset + k].vertex_index;
        if (index < 0 || static_cast<std::size_t>(index) >= vertex_count)
          fail(file, "malformed OBJ: face " + std::to_string(f + 1) + " of '" + shape.name +
                         "' refers to vertex " + std::to_string(index + 1) + " but the file has " +
                         std::to_string(vertex_count) + " vertices");
        for (int c = 0; c < 3; ++c) p[k][c] = attrib.vertices[3 * static_cast<std::size_t>(index) + c];
      }
      offset += n;
      // Face normal from the winding (counter-clockwise seen from outside).
      const float e1[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
      const float e2[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
      float nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      const float len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
      if (len <= 0.0f) continue;  // degenerate triangle: nothing to draw
      for (float& c : nrm) c /= len;
      for (const auto& v : p) {
        mesh.positions.insert(mesh.positions.end(), v, v + 3);
        mesh.normals.insert(mesh.normals.end(), nrm, nrm + 3);
        y_min = any ? std::min(y_min, v[1]) : v[1];
        y_max = any ? std::max(y_max, v[1]) : v[1];
        any = true;
      }
    }
  }
  if (mesh.positions.empty()) fail(file, "malformed OBJ: no faces (expected 'v' and 'f' lines)");
  mesh.span = y_max - y_min;
  if (mesh.span <= 0.0f) fail(file, "malformed OBJ: the mesh has no extent along y (the wing span)");
  return mesh;
}

}  // namespace starling::render
