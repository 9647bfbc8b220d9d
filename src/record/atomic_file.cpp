#include "starling/record/atomic_file.hpp"

#include <cerrno>
#include <cstring>

#include "starling/common/errors.hpp"

namespace starling {

namespace {
constexpr std::size_t kBufferBytes = 1 << 20;
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::string name = ".";
  name += target_.filename().string();
  name += ".partial";  // built step by step: GCC 12 gives a false -Wrestrict on "." + s + "..."
  partial_ = target_.parent_path() / name;
  file_ = std::fopen(partial_.c_str(), "wb");
  if (!file_) throw OutputError(partial_.string() + ": cannot create: " + std::strerror(errno));
  buffer_.reserve(kBufferBytes);
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);  // uncommitted: the .partial file stays as evidence
}

void AtomicFile::write(std::string_view data) {
  buffer_.append(data);
  if (buffer_.size() >= kBufferBytes) flush_buffer();
}

void AtomicFile::flush_buffer() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw OutputError(partial_.string() + ": write failed: " + std::strerror(errno));
  buffer_.clear();
}

void AtomicFile::commit() {
  if (!file_) return;
  flush_buffer();
  // fclose() can be the call that reports a full disk (the last buffered block): check both.
  const bool flushed = std::fflush(file_) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed)
    throw OutputError(partial_.string() + ": write failed: " + std::strerror(flushed ? errno : flush_errno));
  std::error_code ec;
  std::filesystem::rename(partial_, target_, ec);
  if (ec) throw OutputError(target_.string() + ": cannot rename into place: " + ec.message());
}

void write_file_atomically(const std::filesystem::path& target, std::string_view data) {
  AtomicFile f(target);
  f.write(data);
  f.commit();
}

}  // namespace starling
