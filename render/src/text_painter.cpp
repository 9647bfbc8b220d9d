#include "starling/render/text_painter.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include <stb_truetype.h>

#include "starling/common/errors.hpp"

namespace starling::render {

TextPainter::TextPainter(const std::filesystem::path& font_file, int pixel_height) {
  std::ifstream in(font_file, std::ios::binary);
  if (!in) throw InputError(font_file.string() + ": font not found (the overlay needs a TrueType font, e.g. fonts-dejavu-core)");
  const std::vector<unsigned char> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  const int offset = data.size() < 12 ? -1 : stbtt_GetFontOffsetForIndex(data.data(), 0);
  if (offset < 0 || !stbtt_InitFont(&info, data.data(), offset))
    throw InputError(font_file.string() + ": not a TrueType font stb_truetype can read");

  const float scale = stbtt_ScaleForPixelHeight(&info, static_cast<float>(pixel_height));
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  ascent_ = static_cast<int>(std::lround(ascent * scale));
  line_height_ = static_cast<int>(std::lround((ascent - descent + gap) * scale));

  // Bake printable ASCII; grow the atlas until every glyph fits.
  stbtt_bakedchar baked[kCount];
  for (atlas_size_ = 128; atlas_size_ <= 4096; atlas_size_ *= 2) {
    atlas_.assign(static_cast<std::size_t>(atlas_size_) * atlas_size_, 0);
    if (stbtt_BakeFontBitmap(data.data(), offset, static_cast<float>(pixel_height), atlas_.data(), atlas_size_,
                             atlas_size_, kFirst, kCount, baked) > 0)
      break;
  }
  if (atlas_size_ > 4096) throw InputError(font_file.string() + ": glyphs do not fit a 4096 px atlas at this size");
  for (int i = 0; i < kCount; ++i)
    glyphs_[static_cast<std::size_t>(i)] = {baked[i].x0, baked[i].y0, baked[i].x1, baked[i].y1,
                                            baked[i].xoff, baked[i].yoff, baked[i].xadvance};
}

const TextPainter::Glyph& TextPainter::glyph(char c) const {
  const int code = static_cast<unsigned char>(c);
  const int index = code >= kFirst && code < kFirst + kCount ? code - kFirst : '?' - kFirst;
  return glyphs_[static_cast<std::size_t>(index)];
}

int TextPainter::width(std::string_view text) const {
  float x = 0.0f;
  for (char c : text) x += glyph(c).xadvance;
  return static_cast<int>(std::ceil(x));
}

void TextPainter::draw(Image& image, int x, int y, std::string_view text, Colour colour) const {
  const auto rgb = colour.bytes();
  float pen = static_cast<float>(x);
  for (char c : text) {
    const Glyph& g = glyph(c);
    // Glyph boxes snap to whole pixels, so text is byte-identical wherever it is drawn.
    const int gx = static_cast<int>(std::lround(pen + g.xoff));
    const int gy = static_cast<int>(std::lround(static_cast<float>(y) + g.yoff));
    for (int v = g.y0; v < g.y1; ++v) {
      const int py = gy + (v - g.y0);
      if (py < 0 || py >= image.height) continue;
      for (int u = g.x0; u < g.x1; ++u) {
        const int px = gx + (u - g.x0);
        if (px < 0 || px >= image.width) continue;
        const int a = atlas_[static_cast<std::size_t>(v) * atlas_size_ + u];
        if (a == 0) continue;
        std::uint8_t* p = image.at(px, py);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((rgb[k] * a + p[k] * (255 - a) + 127) / 255);
      }
    }
    pen += g.xadvance;
  }
}

void fill_rect(Image& image, int x, int y, int w, int h, Colour colour, float alpha) {
  const auto rgb = colour.bytes();
  const int a = static_cast<int>(std::lround(std::clamp(alpha, 0.0f, 1.0f) * 255.0f));
  for (int py = std::max(y, 0); py < std::min(y + h, image.height); ++py)
    for (int px = std::max(x, 0); px < std::min(x + w, image.width); ++px) {
      std::uint8_t* p = image.at(px, py);
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((rgb[k] * a + p[k] * (255 - a) + 127) / 255);
    }
}

}  // namespace starling::render
