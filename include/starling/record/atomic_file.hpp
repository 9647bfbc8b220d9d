#pragma once
// An output file that appears under its real name only when complete: data
// goes to `.NAME.partial` beside it and commit() renames it into place. A
// crash therefore never leaves a file that looks complete.

#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace starling {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends; data is buffered and written in large blocks.
  void write(std::string_view data);
  /// Flushes, closes and renames into place. Throws OutputError on I/O failure (e.g. a full disk).
  void commit();
  const std::filesystem::path& target() const { return target_; }

 private:
  void flush_buffer();
  std::filesystem::path target_;
  std::filesystem::path partial_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
};

/// Writes a whole small file atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view data);

}  // namespace starling
