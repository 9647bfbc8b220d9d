#pragma once
// Reads a run directory written by `starling run` (docs/FORMATS.md) back as
// snapshots, sample by sample, streaming (memory does not grow with the run):
// scenario.yaml for the obstacle shapes, names and settings; trajectory.csv,
// leader.csv, obstacles.csv and metrics.csv for the recorded states, through
// the same strict reader as `plot` (report::CsvReader, read_run_summary).

#include <filesystem>
#include <memory>

#include "starling/render/scene_snapshot.hpp"
#include "starling/scenario/scenario.hpp"

namespace starling::render {

class RecordedRun {
 public:
  /// Opens the files. Throws InputError naming the file that is missing, lacks
  /// a column, is of another format version, or a scenario.yaml that does not load.
  explicit RecordedRun(const std::filesystem::path& run_dir);
  ~RecordedRun();
  RecordedRun(const RecordedRun&) = delete;
  RecordedRun& operator=(const RecordedRun&) = delete;

  const Scenario& scenario() const;
  /// Fills `out` (all but trails and rays) with the next recorded sample;
  /// false after the last one. Throws InputError `file:line: ...` on a bad
  /// row or files whose samples disagree in time.
  bool next(SceneSnapshot& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::render
