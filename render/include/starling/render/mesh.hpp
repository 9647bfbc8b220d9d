#pragma once
// Triangle meshes for the renderer, from Wavefront OBJ (the world's reader, obj_file.hpp).

#include <array>
#include <filesystem>
#include <span>
#include <vector>

#include "starling/world/obj_file.hpp"

namespace starling::render {

/// Flat-shaded triangles ready for glDrawArrays: three vertices per triangle,
/// each with the face normal. Body frame of the asset (assets/uav.obj: x
/// forward, y left, z up, metres).
struct TriangleMesh {
  std::vector<float> positions;  ///< x, y, z per vertex
  std::vector<float> normals;    ///< unit face normal per vertex
  float span = 0.0f;             ///< m, extent along y (wing span)

  int vertex_count() const { return static_cast<int>(positions.size() / 3); }
};

/// Flat-shaded triangles of an OBJ file (mesh obstacles, the UAV).
TriangleMesh flat_shaded(std::span<const Vec3> vertices, std::span<const std::array<int, 3>> triangles);

/// Loads an OBJ file through read_obj_file (polygons are triangulated; materials are ignored).
/// Throws InputError naming the file if it is missing, does not parse, has
/// no faces, or has an index or coordinate that is out of range or not finite.
TriangleMesh load_obj_mesh(const std::filesystem::path& file);

}  // namespace starling::render
