#include "starling/report/run_dir.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/report/run_summary.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::report {

std::filesystem::path RunDir::file(const char* name) const {
  const std::filesystem::path f = dir / name;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(f, ec))
    throw InputError(f.string() + ": cannot read (is this a run directory written by `starling run`?)");
  return f;
}

RunDir open_run_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": not a directory (expected a run directory written by `starling run`)");
  RunDir r;
  r.dir = dir;
  r.summary = read_run_summary(dir / "summary.json");
  r.scenario = load_scenario(r.file("scenario.yaml").string());
  // The count sizes the tracks: it must be the scenario's, not any number a file claims.
  if (r.summary["uav_count"].get<std::uint64_t>() != static_cast<std::uint64_t>(r.scenario.swarm.count))
    throw InputError((dir / "summary.json").string() + ": field \"uav_count\": expected " +
                     std::to_string(r.scenario.swarm.count) + " (swarm.count of scenario.yaml), found " +
                     r.summary["uav_count"].dump());
  return r;
}

RunCsv::RunCsv(const RunDir& run, const char* file, std::span<const schema::Column> columns)
    : names_(schema::names(columns)), in_(run.file(file), names_) {}

std::size_t RunCsv::index(std::string_view column) const {
  for (std::size_t k = 0; k < names_.size(); ++k)
    if (names_[k] == column) return k;
  assert(false && "column not in the schema of this file");
  return 0;
}

std::size_t RunCsv::index_cell(std::string_view column, std::size_t limit, const char* what) const {
  const double v = number(column);
  // Range first: converting a huge double to an integer is undefined.
  if (!(v >= 0) || v >= static_cast<double>(limit) || v != std::floor(v)) {
    std::ostringstream msg;
    msg << "column \"" << column << "\": ";
    if (limit == 0) msg << "expected no rows (the scenario has no " << what << ")";
    else msg << "expected a " << what << " index 0 to " << limit - 1;
    msg << ", found " << v;
    in_.fail(msg.str());
  }
  return static_cast<std::size_t>(v);
}

int RunCsv::count_cell(std::string_view column) const {
  const double v = number(column);
  if (!(v >= 0) || v > std::numeric_limits<int>::max() || v != std::floor(v)) {
    std::ostringstream msg;
    msg << "column \"" << column << "\": expected a count (a whole number, 0 or more), found " << v;
    in_.fail(msg.str());
  }
  return static_cast<int>(v);
}

}  // namespace starling::report
