#include "starling/render/png_writer.hpp"

#include <string_view>

#include "starling/record/atomic_file.hpp"

namespace starling::render {

PngWriter::PngWriter(std::size_t capacity) : capacity_(capacity < 1 ? 1 : capacity), worker_(1, [this] { work(); }) {}

PngWriter::~PngWriter() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void PngWriter::rethrow_locked() {
  if (error_) std::rethrow_exception(error_);
}

void PngWriter::submit(std::filesystem::path file, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < capacity_ || error_; });
  rethrow_locked();
  queue_.push_back({std::move(file), std::move(image)});
  lock.unlock();
  changed_.notify_all();
}

void PngWriter::finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
  rethrow_locked();
}

std::size_t PngWriter::written() const {
  std::lock_guard lock(mutex_);
  return written_;
}

void PngWriter::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
    if (queue_.empty()) return;  // closing with nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // a slot is free
    std::exception_ptr failure;
    try {
      const std::vector<std::uint8_t> png = encode_png(job.image);
      write_file_atomically(job.file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failure) {
      if (!error_) error_ = failure;
      queue_.clear();  // later frames would only add gaps to a sequence that already has one
    } else {
      ++written_;
    }
    changed_.notify_all();
  }
}

}  // namespace starling::render
