#pragma once
// Triangle meshes for the renderer, loaded from Wavefront OBJ with tinyobjloader.

#include <filesystem>
#include <vector>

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

/// Loads an OBJ file (polygons are triangulated; materials are ignored).
/// Throws InputError naming the file if it is missing, does not parse, has
/// no faces, or has an index or coordinate that is out of range or not finite.
TriangleMesh load_obj_mesh(const std::filesystem::path& file);

}  // namespace starling::render
