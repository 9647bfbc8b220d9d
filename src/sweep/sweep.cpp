#include "starling/sweep/sweep.hpp"

#include <algorithm>
#include <thread>

#include "starling/common/errors.hpp"
#include "starling/record/atomic_file.hpp"
#include "starling/sweep/executor.hpp"
#include "starling/sweep/plots.hpp"
#include "starling/sweep/tables.hpp"

namespace starling::sweep {

namespace {
/// Result files of a finished sweep; removed when a new attempt starts.
constexpr const char* kResultFiles[] = {"runs.csv", "aggregate.csv", "timing.csv", "sweep.yaml"};
}  // namespace

int resolve_jobs(int jobs) {
  if (jobs > 0) return jobs;
  return std::max(1u, std::thread::hardware_concurrency());
}

SweepSession::SweepSession(const SweepOptions& options)
    : options_(options), spec_(load_sweep_file(options.sweep_file)), list_(build_run_list(spec_)),
      store_(options.out_dir), rows_(list_.runs.size()) {}

void SweepSession::open_output() {
  namespace fs = std::filesystem;
  const fs::path& dir = options_.out_dir;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": exists and is not a directory");
    // Only a sweep's own directory is reused (resume); anything else is refused.
    if (!fs::is_empty(dir, ec) && !fs::is_directory(dir / "runs", ec))
      throw InputError(dir.string() + ": output directory exists, is not empty and holds no sweep (no runs/); "
                       "choose another --out");
  }
  store_.create();
  for (const char* f : kResultFiles) fs::remove(dir / f, ec);
  fs::remove_all(dir / "plots", ec);
  // Partial files of a process killed while writing a row.
  for (const auto& e : fs::directory_iterator(dir / "runs", ec))
    if (e.path().extension() == ".partial") fs::remove(e.path(), ec);

  for (const RunSpec& r : list_.runs) {
    if (auto row = store_.load(r)) {
      failed_ += row->status != RowStatus::complete;
      rows_[r.index] = std::move(*row);
      ++resumed_;
    }
  }
  done_ = resumed_;
  progress_.emplace(list_.runs.size(), resumed_, options_.quiet);
}

std::vector<const RunSpec*> SweepSession::todo() const {
  std::vector<const RunSpec*> out;
  for (const RunSpec& r : list_.runs)
    if (!rows_[r.index]) out.push_back(&r);
  const std::size_t seeds = spec_.seeds.size();
  // Seeds are innermost in canonical order, so index % seeds is the seed's position.
  std::stable_sort(out.begin(), out.end(),
                   [seeds](const RunSpec* a, const RunSpec* b) { return a->index % seeds < b->index % seeds; });
  return out;
}

void SweepSession::record(const RunSpec& run, RunRow&& row) {
  if (row.status == RowStatus::interrupted) return;  // no result: done again next time
  if (is_result(row.status)) {
    try {
      store_.save(run, row);
    } catch (const std::exception& e) {
      // The row still counts for this sweep; only resuming it is lost.
      std::fprintf(stderr, "\nwarning: %s\n", e.what());
    }
  }
  failed_ += row.status == RowStatus::fault || row.status == RowStatus::error;
  lost_ += row.status == RowStatus::lost;
  if (row.status == RowStatus::lost && lost_message_.empty()) lost_message_ = row.message;
  rows_[run.index] = std::move(row);
  ++done_;
  if (progress_) progress_->update(done_, failed_ + lost_);
}

SweepOutcome SweepSession::finish() {
  SweepOutcome out;
  out.runs = list_.runs.size();
  out.done = done_;
  out.resumed = resumed_;
  out.failed = failed_;
  out.lost = lost_;
  out.lost_message = lost_message_;
  if (progress_) progress_->finish(done_, failed_ + lost_);
  const bool all = std::all_of(rows_.begin(), rows_.end(), [](const auto& r) { return r.has_value(); });
  if (!all || (options_.stop && options_.stop->load())) {
    out.interrupted = true;
    return out;
  }
  std::vector<RunRow> rows;
  rows.reserve(rows_.size());
  for (auto& r : rows_) rows.push_back(*r);
  const auto& dir = options_.out_dir;
  try {
    write_file_atomically(dir / "sweep.yaml", spec_.text);
    write_runs_csv(dir / "runs.csv", spec_, list_, rows);
    write_aggregate_csv(dir / "aggregate.csv", spec_, list_, rows);
    write_timing_csv(dir / "timing.csv", list_, rows);
  } catch (const OutputError&) {
    // Some tables but not all would pass for a finished sweep: none, and the next start writes them.
    std::error_code ec;
    for (const char* f : kResultFiles) std::filesystem::remove(dir / f, ec);
    throw;
  }
  if (options_.plots) {
    try {
      out.plots = write_plots(dir, spec_, list_, rows);
    } catch (const PlotError& e) {
      out.plot_warning = e.what();
    }
  }
  return out;
}

SweepOutcome run_sweep(const SweepOptions& options) {
  SweepSession session(options);
  session.open_output();
  ExecutorOptions ex;
  ex.jobs = resolve_jobs(options.jobs);
  ex.keep_runs = options.keep_runs;
  ex.keep_dir = [&session](const RunSpec& r) { return session.store().run_dir(r); };
  ex.stop = options.stop;
  execute_threaded(session.spec(), session.todo(), ex,
                   [&session](const RunSpec& r, RunRow&& row) { session.record(r, std::move(row)); });
  return session.finish();
}

}  // namespace starling::sweep
