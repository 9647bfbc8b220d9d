#include "starling/render/image.hpp"

namespace starling::render {

namespace {

/// The box filter with the factor known at compile time, so the inner loops unroll.
template <int F>
void downsample_fixed(const std::uint8_t* rgba, int w, int h, Image& out) {
  const std::size_t src_stride = static_cast<std::size_t>(w) * F * 4;
  constexpr unsigned n = F * F;
  for (int y = 0; y < h; ++y) {
    std::uint8_t* dst = out.at(0, y);
    const std::uint8_t* row0 = rgba + static_cast<std::size_t>(y) * F * src_stride;
    for (int x = 0; x < w; ++x) {
      unsigned r = 0, g = 0, b = 0;
      for (int dy = 0; dy < F; ++dy) {
        const std::uint8_t* s = row0 + dy * src_stride + static_cast<std::size_t>(x) * F * 4;
        for (int dx = 0; dx < F; ++dx) {
          r += s[4 * dx];
          g += s[4 * dx + 1];
          b += s[4 * dx + 2];
        }
      }
      dst[0] = static_cast<std::uint8_t>((r + n / 2) / n);
      dst[1] = static_cast<std::uint8_t>((g + n / 2) / n);
      dst[2] = static_cast<std::uint8_t>((b + n / 2) / n);
      dst += 3;
    }
  }
}

}  // namespace

void downsample_rgba(const std::uint8_t* rgba, int w, int h, int factor, Image& out) {
  if (out.width != w || out.height != h) out = Image(w, h);
  switch (factor) {
    case 1: return downsample_fixed<1>(rgba, w, h, out);
    case 2: return downsample_fixed<2>(rgba, w, h, out);
    case 3: return downsample_fixed<3>(rgba, w, h, out);
    case 4: return downsample_fixed<4>(rgba, w, h, out);
    default: break;
  }
  // Any other factor: the same filter with the factor at run time.
  const std::size_t src_stride = static_cast<std::size_t>(w) * factor * 4;
  const unsigned n = static_cast<unsigned>(factor * factor);
  for (int y = 0; y < h; ++y) {
    std::uint8_t* dst = out.at(0, y);
    const std::uint8_t* row0 = rgba + static_cast<std::size_t>(y) * factor * src_stride;
    for (int x = 0; x < w; ++x) {
      unsigned sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* s = row0 + dy * src_stride + static_cast<std::size_t>(x) * factor * 4;
        for (int dx = 0; dx < factor; ++dx, s += 4)
          for (int k = 0; k < 3; ++k) sum[k] += s[k];
      }
      for (int k = 0; k < 3; ++k) dst[k] = static_cast<std::uint8_t>((sum[k] + n / 2) / n);
      dst += 3;
    }
  }
}

}  // namespace starling::render
