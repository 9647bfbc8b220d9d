// PNG encoding round-trips through stb_image; the asynchronous writer writes
// every queued frame, blocks at its bound, and reports a failure naming the file.

#include "starling/render/png_writer.hpp"

#include <gtest/gtest.h>

#include <stb/stb_image.h>

#include <fstream>
#include <iterator>

#include "support/test_support.hpp"

namespace starling::render {
namespace {

Image pattern(int w, int h, int seed) {
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 3 + seed);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = static_cast<std::uint8_t>((x ^ y) + seed);
    }
  return im;
}

Image decode(const std::vector<std::uint8_t>& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load_from_memory(png.data(), static_cast<int>(png.size()), &w, &h, &n, 3);
  Image im;
  if (!data) return im;
  im = Image(w, h);
  std::copy(data, data + static_cast<std::size_t>(w) * h * 3, im.rgb.begin());
  stbi_image_free(data);
  return im;
}

/// "f<i>.png", built step by step (GCC 12 gives a false -Wrestrict on "f" + s + ".png").
std::string name(int i) {
  std::string n = "f";
  n += std::to_string(i);
  n += ".png";
  return n;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(PngEncode, RoundTripsExactly) {
  const Image im = pattern(37, 23, 7);
  const auto png = encode_png(im);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');
  const Image back = decode(png);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.rgb, im.rgb);
  EXPECT_EQ(encode_png(im), png);  // deterministic
}

TEST(PngWriter, WritesEveryQueuedFrame) {
  const auto dir = test::scratch_dir();
  {
    PngWriter writer(2);  // fewer slots than frames: submit() has to wait
    for (int i = 0; i < 7; ++i) writer.submit(dir / name(i), pattern(64, 48, i));
    writer.finish();
    EXPECT_EQ(writer.written(), 7u);
  }
  for (int i = 0; i < 7; ++i) {
    const auto f = dir / name(i);
    EXPECT_EQ(decode(read_bytes(f)).rgb, pattern(64, 48, i).rgb) << f;
  }
  // Only complete files: no partial leftovers.
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".png") << e.path();
}

TEST(PngWriter, FailureNamesTheFile) {
  const auto file = test::scratch_dir() / "no_such_dir" / "f.png";
  PngWriter writer;
  writer.submit(file, pattern(8, 8, 0));
  try {
    writer.finish();
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("f.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace starling::render
