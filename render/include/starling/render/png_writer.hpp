#pragma once
// PNG encoding and an asynchronous frame writer. Encoding runs on a worker
// thread behind a bounded queue, so a run only waits for the encoder when
// `capacity` frames are already pending (memory stays bounded). Output is
// deterministic: the same image always gives the same bytes.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <vector>

#include "starling/common/work_pool.hpp"
#include "starling/render/image.hpp"

namespace starling::render {

/// The image as PNG bytes (8-bit RGB; stb_image_write with zlib deflate).
std::vector<std::uint8_t> encode_png(const Image& image);

class PngWriter {
 public:
  explicit PngWriter(std::size_t capacity = 4);
  /// Finishes pending frames; errors are then dropped (call finish() to see them).
  ~PngWriter();
  PngWriter(const PngWriter&) = delete;
  PngWriter& operator=(const PngWriter&) = delete;

  /// Queues `image` to be written to `file` (atomically: it appears complete
  /// or not at all). Blocks while `capacity` frames are pending. Rethrows the
  /// first write failure so far.
  void submit(std::filesystem::path file, Image image);
  /// Waits until every queued frame is written; rethrows the first failure.
  void finish();
  /// Frames written so far.
  std::size_t written() const;

 private:
  struct Job {
    std::filesystem::path file;
    Image image;
  };
  void work();
  void rethrow_locked();

  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool busy_ = false;
  bool closing_ = false;
  std::size_t written_ = 0;
  std::exception_ptr error_;
  WorkerThreads worker_;  // last: it starts once everything it uses exists
};

}  // namespace starling::render
