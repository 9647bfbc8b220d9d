#pragma once
// Resume: every finished run's row is kept as DIR/runs/<run id>.json, written
// atomically (temp name + rename), so a sweep killed at any moment leaves
// only whole results. A restarted sweep reuses a stored row only when its run
// id and fingerprint (the resolved scenario and seed) match the current run.

#include <filesystem>
#include <optional>

#include "starling/sweep/run_row.hpp"

namespace starling::sweep {

class ResultStore {
 public:
  /// `dir` is the sweep's output directory; rows go to dir/runs/.
  explicit ResultStore(std::filesystem::path dir);

  /// Creates dir/runs/ if needed. @throws InputError if it cannot.
  void create() const;
  /// The stored row of `run`, if there is a valid one for it (a result status,
  /// matching id and fingerprint); a stale or unreadable file is ignored.
  std::optional<RunRow> load(const RunSpec& run) const;
  /// Stores a row (only result statuses; others are ignored). @throws std::runtime_error on I/O failure.
  void save(const RunSpec& run, const RunRow& row) const;

  std::filesystem::path row_file(const RunSpec& run) const;
  /// Where --keep-runs puts the run's own outputs.
  std::filesystem::path run_dir(const RunSpec& run) const;

 private:
  std::filesystem::path runs_;
};

}  // namespace starling::sweep
