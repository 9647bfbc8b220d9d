#include "starling/world/obj_file.hpp"

#include <Eigen/Geometry>  // cross products
#include <cmath>
#include <system_error>

#include <tiny_obj_loader.h>

#include "starling/common/errors.hpp"

namespace starling {

namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& what) {
  throw InputError(file.string() + ": " + what);
}

/// tinyobjloader's first message line, which carries "line N" when it has one.
std::string first_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

}  // namespace

ObjTriangles read_obj_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, "OBJ file not found");

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config)) fail(file, "malformed OBJ: " + first_line(reader.Error()));

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  ObjTriangles out;
  out.vertices.reserve(attrib.vertices.size() / 3);
  for (std::size_t i = 0; i + 2 < attrib.vertices.size(); i += 3) {
    const Vec3 v(attrib.vertices[i], attrib.vertices[i + 1], attrib.vertices[i + 2]);
    if (!v.allFinite()) fail(file, "malformed OBJ: vertex " + std::to_string(i / 3 + 1) + " has a coordinate that is not a finite number");
    out.vertices.push_back(v);
  }
  const std::size_t vertex_count = out.vertices.size();
  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (n != 3) fail(file, "malformed OBJ: face " + std::to_string(f + 1) + " of '" + shape.name + "' has " +
                                 std::to_string(n) + " vertices after triangulation");
      std::array<int, 3> t{};
      for (std::size_t k = 0; k < 3; ++k) {
        const int index = shape.mesh.indices[offset + k].vertex_index;
        if (index < 0 || static_cast<std::size_t>(index) >= vertex_count)
          fail(file, "malformed OBJ: face " + std::to_string(f + 1) + " of '" + shape.name + "' refers to vertex " +
                         std::to_string(index + 1) + " but the file has " + std::to_string(vertex_count) + " vertices");
        t[k] = index;
      }
      offset += n;
      const Vec3& a = out.vertices[static_cast<std::size_t>(t[0])];
      const Vec3 e1 = out.vertices[static_cast<std::size_t>(t[1])] - a, e2 = out.vertices[static_cast<std::size_t>(t[2])] - a;
      if (e1.cross(e2).norm() > 0.0) out.triangles.push_back(t);  // zero area: nothing to hit or draw
    }
  }
  if (out.triangles.empty()) fail(file, "malformed OBJ: no faces with an area (expected 'v' and 'f' lines)");
  return out;
}

}  // namespace starling
