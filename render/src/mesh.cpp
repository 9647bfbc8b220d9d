#include "starling/render/mesh.hpp"

#include <Eigen/Geometry>  // cross products
#include <algorithm>
#include <system_error>

#include "starling/common/errors.hpp"
#include "starling/world/obj_file.hpp"

namespace starling::render {

TriangleMesh flat_shaded(std::span<const Vec3> vertices, std::span<const std::array<int, 3>> triangles) {
  TriangleMesh mesh;
  mesh.positions.reserve(9 * triangles.size());
  mesh.normals.reserve(9 * triangles.size());
  for (const auto& t : triangles) {
    const Vec3& a = vertices[static_cast<std::size_t>(t[0])];
    const Vec3& b = vertices[static_cast<std::size_t>(t[1])];
    const Vec3& c = vertices[static_cast<std::size_t>(t[2])];
    const Vec3 n = (b - a).cross(c - a).normalized();  // winding: counter-clockwise seen from outside
    for (const Vec3* v : {&a, &b, &c})
      for (int k = 0; k < 3; ++k) {
        mesh.positions.push_back(static_cast<float>((*v)[k]));
        mesh.normals.push_back(static_cast<float>(n[k]));
      }
  }
  return mesh;
}

TriangleMesh load_obj_mesh(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw InputError(file.string() +
                     ": UAV mesh not found (the renderer needs the OBJ asset; set STARLING_ASSET_DIR if assets/ moved)");
  const ObjTriangles obj = read_obj_file(file);
  TriangleMesh mesh = flat_shaded(obj.vertices, obj.triangles);
  float y_min = mesh.positions[1], y_max = mesh.positions[1];
  for (std::size_t i = 1; i < mesh.positions.size(); i += 3) {
    y_min = std::min(y_min, mesh.positions[i]);
    y_max = std::max(y_max, mesh.positions[i]);
  }
  mesh.span = y_max - y_min;
  if (mesh.span <= 0.0f)
    throw InputError(file.string() + ": malformed OBJ: the mesh has no extent along y (the wing span)");
  return mesh;
}

}  // namespace starling::render
