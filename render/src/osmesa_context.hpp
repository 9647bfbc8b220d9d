#pragma once
// RAII owner of an OSMesa context and the RGBA buffer it renders into
// (rows top to bottom). The only file that includes OSMesa's header.

#include <cstdint>
#include <vector>

namespace starling::render {

class OffscreenContext {
 public:
  /// A context with a 24-bit depth buffer rendering w x h RGBA pixels.
  /// Throws InputError if the size exceeds OSMesa's limits, std::runtime_error
  /// if no context can be created.
  OffscreenContext(int w, int h);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Binds the context and its buffer to the calling thread.
  void begin_frame();
  /// Waits for GL to finish: pixels() then holds the frame.
  void end_frame();
  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixels, valid after end_frame(): RGBA, top row first.
  const std::uint8_t* pixels() const { return buffer_.data(); }

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace starling::render
