#include "osmesa_context.hpp"

#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

#include "starling/common/errors.hpp"

namespace starling::render {

OffscreenContext::OffscreenContext(int w, int h)
    : width_(w), height_(h), buffer_(static_cast<std::size_t>(w) * h * 4, 0) {
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) throw std::runtime_error("OSMesa: cannot create an off-screen GL context");
  GLint max_w = 0, max_h = 0;
  begin_frame();
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if ((max_w > 0 && w > max_w) || (max_h > 0 && h > max_h)) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
    throw InputError("image of " + std::to_string(w) + "x" + std::to_string(h) +
                     " px (size x supersampling) exceeds OSMesa's maximum of " + std::to_string(max_w) + "x" +
                     std::to_string(max_h));
  }
}

OffscreenContext::~OffscreenContext() {
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::begin_frame() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa: cannot bind the off-screen buffer");
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 of the buffer is the top of the image
}

void OffscreenContext::end_frame() { glFinish(); }

}  // namespace starling::render
