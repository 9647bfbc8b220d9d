// The supersampling box filter: each output pixel is the rounded mean of its block.

#include "starling/render/image.hpp"

#include <gtest/gtest.h>

namespace starling::render {
namespace {

TEST(Downsample, AveragesEachBlockAndDropsAlpha) {
  for (int f : {1, 2, 3, 5}) {
    const int w = 3, h = 2;
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w * f) * (h * f) * 4);
    for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 37) % 251);
    Image out;
    downsample_rgba(rgba.data(), w, h, f, out);
    ASSERT_EQ(out.width, w);
    ASSERT_EQ(out.height, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          unsigned sum = 0;
          for (int dy = 0; dy < f; ++dy)
            for (int dx = 0; dx < f; ++dx)
              sum += rgba[((static_cast<std::size_t>(y * f + dy) * (w * f)) + (x * f + dx)) * 4 + k];
          const unsigned n = static_cast<unsigned>(f * f);
          EXPECT_EQ(out.at(x, y)[k], (sum + n / 2) / n) << "factor " << f << " at " << x << "," << y;
        }
  }
}

}  // namespace
}  // namespace starling::render
