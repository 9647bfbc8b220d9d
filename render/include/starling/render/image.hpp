#pragma once
// An 8-bit RGB image in memory, rows top to bottom.

#include <cstdint>
#include <vector>

namespace starling::render {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes, row-major, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  std::uint8_t* at(int x, int y) { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* at(int x, int y) const { return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
};

/// Box-filters an RGBA buffer of (w * factor) x (h * factor) pixels, rows top
/// to bottom, down to a w x h RGB image (the anti-aliasing of supersampling).
/// Rounds to nearest; the alpha channel is ignored.
void downsample_rgba(const std::uint8_t* rgba, int w, int h, int factor, Image& out);

}  // namespace starling::render
