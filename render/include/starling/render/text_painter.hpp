#pragma once
// Text drawn into an Image with a TrueType font rasterised by stb_truetype
// (printable ASCII baked once into a glyph atlas at a fixed pixel height).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

#include "starling/render/image.hpp"
#include "starling/render/palette.hpp"

namespace starling::render {

class TextPainter {
 public:
  /// Loads the font and bakes its glyphs at `pixel_height` px. Throws
  /// InputError naming the file if it is missing or not a usable TrueType font.
  TextPainter(const std::filesystem::path& font_file, int pixel_height);

  int line_height() const { return line_height_; }
  int ascent() const { return ascent_; }
  /// Width in pixels of the text as draw() would lay it out.
  int width(std::string_view text) const;
  /// Draws text with its baseline at y, starting at x (pixels, top-left
  /// origin), alpha-blended in `colour`. Characters outside printable ASCII
  /// are drawn as '?'. Pixels outside the image are skipped.
  void draw(Image& image, int x, int y, std::string_view text, Colour colour) const;

 private:
  struct Glyph {
    std::uint16_t x0, y0, x1, y1;  // atlas rectangle
    float xoff, yoff, xadvance;
  };
  static constexpr int kFirst = 32, kCount = 95;
  int atlas_size_ = 0;
  std::vector<std::uint8_t> atlas_;
  std::array<Glyph, kCount> glyphs_{};
  int line_height_ = 0;
  int ascent_ = 0;
  const Glyph& glyph(char c) const;
};

/// Blends a rectangle of `colour` at `alpha` (0..1) into the image (clipped).
void fill_rect(Image& image, int x, int y, int w, int h, Colour colour, float alpha);

}  // namespace starling::render
