#pragma once
// The 3-D pass: draws a snapshot into the current GL context (the renderer
// has bound it) with the camera's matrices. Legacy fixed-function GL.

#include "starling/render/camera.hpp"
#include "starling/render/mesh.hpp"
#include "starling/render/scene_snapshot.hpp"

namespace starling::render {

/// Meshes the pass draws, built once per renderer.
struct SceneMeshes {
  TriangleMesh uav;
  TriangleMesh cylinder, sphere, cube, octahedron;
};

/// Spacing of the minor ground-grid lines, m (1, 10, 100 or 1000): the
/// smallest that leaves >= 16 px between lines on the ground below the
/// camera's target.
double grid_spacing(const CameraView& view);

/// Clears and draws everything but the overlay. `supersample` scales line
/// widths and marker sizes given in final-image pixels.
void draw_scene(const SceneSnapshot& scene, const CameraView& view, const SceneMeshes& meshes, int supersample);

}  // namespace starling::render
