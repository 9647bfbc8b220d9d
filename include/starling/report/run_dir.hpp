#pragma once
// A run directory (docs/FORMATS.md) opened for reading: the one entry point of
// every reader of run directories (plot, compare, render, view). It checks the
// directory, summary.json and scenario.yaml, and opens each CSV file requiring
// the columns of the schema (metrics/run_schema.hpp): extra columns are
// tolerated, a missing one is refused with `file:1`.

#include <filesystem>
#include <span>

#include <nlohmann/json.hpp>

#include "starling/metrics/run_schema.hpp"
#include "starling/report/csv_reader.hpp"
#include "starling/scenario/scenario.hpp"

namespace starling::report {

struct RunDir {
  std::filesystem::path dir;
  nlohmann::json summary;  ///< checked by read_run_summary
  Scenario scenario;       ///< scenario.yaml; its swarm.count equals summary "uav_count"

  /// `dir/name`. @throws InputError "cannot read" if it is not a regular file.
  std::filesystem::path file(const char* name) const;
};

/// @throws InputError naming the directory or the file and field at fault.
RunDir open_run_dir(const std::filesystem::path& dir);

/// One of the run's CSV files, read row by row with every schema column required.
class RunCsv {
 public:
  RunCsv(const RunDir& run, const char* file, std::span<const schema::Column> columns);
  /// Reads the next row; false at the end. Throws as CsvReader::next.
  bool next() { return in_.next(); }
  double number(std::string_view column) const { return in_.number(index(column)); }
  std::string_view text(std::string_view column) const { return in_.text(index(column)); }
  /// A column that must hold a whole number in [0, limit); `what` names the entity in the message.
  std::size_t index_cell(std::string_view column, std::size_t limit, const char* what) const;
  /// A column that must hold a count: a whole number from 0 to INT_MAX.
  int count_cell(std::string_view column) const;
  const CsvReader& reader() const { return in_; }

 private:
  std::size_t index(std::string_view column) const;
  std::vector<std::string> names_;
  CsvReader in_;
};

}  // namespace starling::report
