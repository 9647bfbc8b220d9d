#pragma once
// Reads one of a run's CSV files (docs/FORMATS.md) row by row, strictly: the
// one reader behind `plot`, `compare` and `render`. Columns are found by header
// name (extra columns, as a later format version may add, are ignored); every
// row must have the header's width and end with a line break (a missing one
// means the file was cut short); numbers must be finite, or `inf`/`-inf` where
// the format writes "none". Every refusal names `file:line`.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace starling::report {

class CsvReader {
 public:
  /// Opens `file` and reads its header, which must hold every name in `columns`.
  /// @throws InputError `file: cannot read` / `file:1: empty file` / `file:1: missing column "x"`.
  CsvReader(std::filesystem::path file, std::vector<std::string> columns);

  /// Reads the next row (blank lines are skipped); false at the end of the file.
  /// @throws InputError on a row of the wrong width or a last line cut short.
  bool next();

  /// The `k`-th requested column of the current row as a number.
  /// @throws InputError `file:line: column "x": expected a number, found "..."`.
  double number(std::size_t k) const;
  /// The `k`-th requested column of the current row as text.
  std::string_view text(std::size_t k) const { return fields_[index_[k]]; }

  /// Every column name of the header, in file order.
  const std::vector<std::string>& header() const { return header_; }
  std::size_t line() const { return line_; }
  const std::filesystem::path& file() const { return file_; }
  /// Throws InputError `file:line: what` at the current row.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::vector<std::string> header_;
  std::ifstream in_;
  std::size_t width_ = 0;          ///< header fields
  std::vector<std::size_t> index_;  ///< requested column -> field
  std::size_t line_ = 1;
  std::string text_;
  std::vector<std::string_view> fields_;
};

/// Parses a run file's number: shortest-form doubles, `inf` and `-inf`; no NaN, nothing after it.
bool parse_run_number(std::string_view s, double& v);

}  // namespace starling::report
