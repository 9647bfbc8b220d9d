#pragma once
// Unit shapes for obstacles and markers (flat arrays for glDrawArrays) and
// the draw call shared by every mesh. Include only where GL is in use.

#include "starling/render/mesh.hpp"

namespace starling::render {

/// Radius 1, z from 0 to 1; smooth side normals, flat caps.
TriangleMesh unit_cylinder(int segments);
/// Radius 1 centred at the origin, `rings` x `segments` quads.
TriangleMesh unit_sphere(int rings, int segments);
/// Edge 1 centred at the origin.
TriangleMesh unit_cube();
/// Vertices at distance 1 on every axis (the leader's diamond).
TriangleMesh unit_octahedron();

/// Draws the mesh's triangles with the current matrix and colour.
void draw_triangles(const TriangleMesh& mesh);

}  // namespace starling::render
