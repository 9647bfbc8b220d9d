// encode_png(): stb_image_write's PNG writer compiled here with zlib as its
// deflate (STBIW_ZLIB_COMPRESS), which is several times faster than stb's
// built-in compressor. The implementation is static to this file, so it
// cannot clash with Debian's libstb. Third-party code: this file is built
// without warnings (render/CMakeLists.txt).

#include <cstdlib>
#include <cstring>

#include <zlib.h>

#include "starling/render/png_writer.hpp"

namespace {

/// zlib stream of `data` at level 1: on 1280x720 frames it is about 3x faster
/// than level 6 for files about a third larger (docs/PERFORMANCE.md).
unsigned char* zlib_compress(unsigned char* data, int data_len, int* out_len, int /*stb_quality*/) {
  uLongf size = compressBound(static_cast<uLong>(data_len));
  auto* out = static_cast<unsigned char*>(std::malloc(size));
  if (!out) return nullptr;
  if (compress2(out, &size, data, static_cast<uLong>(data_len), 1) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *out_len = static_cast<int>(size);
  return out;
}

}  // namespace

#define STBIW_ZLIB_COMPRESS zlib_compress
#define STBI_WRITE_NO_STDIO
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace starling::render {

namespace {

// Row filter "up" for every row: on rendered frames it gives files as small
// as stb's per-row filter search, in a third of the time.
const bool kFilterChosen = (stbi_write_force_png_filter = 2, true);

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  (void)kFilterChosen;
  int len = 0;
  unsigned char* png = stbi_write_png_to_mem(image.rgb.data(), image.width * 3, image.width, image.height, 3, &len);
  if (!png) throw std::runtime_error("PNG encoding failed (out of memory?)");
  std::vector<std::uint8_t> out(png, png + len);
  STBIW_FREE(png);
  return out;
}

}  // namespace starling::render
