#pragma once
// Reading a whole file into memory: the one place that does it, so that every
// caller (scenario and sweep files, run summaries, page templates, logs) treats
// a missing, unreadable or directory path the same way and words its own error.

#include <filesystem>
#include <optional>
#include <string>

namespace starling {

/// The file's bytes, or nothing if it cannot be opened or read (missing, no
/// permission, a directory).
std::optional<std::string> read_file_text(const std::filesystem::path& file);

}  // namespace starling
