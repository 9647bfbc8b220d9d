#pragma once
// The project's one Wavefront OBJ reader (tinyobjloader): mesh obstacles in
// the world and the renderer's UAV model both load through it.

#include <array>
#include <filesystem>
#include <vector>

#include "starling/common/math.hpp"

namespace starling {

/// The triangles of an OBJ file in the file's own frame and units:
/// polygons triangulated, materials, normals and texture coordinates ignored,
/// triangles of zero area dropped. Winding is the file's.
struct ObjTriangles {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< indices into `vertices`
};

/// Reads `file`. Throws InputError whose message starts with the file's path
/// (and names the line where tinyobjloader reports one) when the file is
/// missing, does not parse, has a coordinate that is not finite, an index out
/// of range, or no triangle with an area.
ObjTriangles read_obj_file(const std::filesystem::path& file);

}  // namespace starling
