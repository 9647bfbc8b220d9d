#pragma once
// A run directory's summary.json read back and checked (docs/FORMATS.md): the
// readers of run directories (plot, compare, render) start here, so a
// directory of another format version is refused before any CSV is read.

#include <filesystem>
#include <nlohmann/json.hpp>

namespace starling::report {

/// The run-directory format this build reads and writes (summary.json "format_version").
inline constexpr int kRunFormatVersion = 1;

/// Reads `file` (a run's summary.json): valid JSON, "format_version" equal to
/// kRunFormatVersion, and the fields readers use with their types.
/// @throws InputError naming the file and the field.
nlohmann::json read_run_summary(const std::filesystem::path& file);

}  // namespace starling::report
