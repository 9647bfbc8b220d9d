#pragma once
// The 2-D overlay drawn over the downsampled frame: a panel with time,
// scenario, controller, order, safety and the grid scale (top left), and the
// colour legend (bottom left).

#include "starling/render/image.hpp"
#include "starling/render/scene_snapshot.hpp"
#include "starling/render/text_painter.hpp"

namespace starling::render {

/// `grid_m` is the spacing of the minor grid lines in metres.
void draw_overlay(Image& image, const SceneSnapshot& scene, const TextPainter& text, double grid_m);

}  // namespace starling::render
