#pragma once
// Reading one of a run's CSV files (docs/FORMATS.md) into columns, through the
// strict CsvReader: columns are found by header name, so columns added at the
// end by a later format version are ignored rather than misread.

#include <filesystem>
#include <string>
#include <vector>

namespace starling::report {

/// A CSV file held as named columns. Numeric columns parse `inf`/`-inf` as
/// infinities (FORMATS.md: "none" where a minimum has nothing to take).
class CsvTable {
 public:
  std::size_t rows() const { return rows_; }
  /// The numeric column `name`; asserts it was requested when reading.
  const std::vector<double>& num(const std::string& name) const;
  /// The text column `name`; asserts it was requested when reading.
  const std::vector<std::string>& text(const std::string& name) const;

 private:
  friend CsvTable read_csv_table(const std::filesystem::path&, const std::vector<std::string>&,
                                 const std::vector<std::string>&);
  std::size_t rows_ = 0;
  std::vector<std::pair<std::string, std::vector<double>>> numeric_;
  std::vector<std::pair<std::string, std::vector<std::string>>> text_;
};

/// Reads `file`, keeping the listed numeric and text columns.
/// @throws InputError as CsvReader does (`file:LINE: ...`).
CsvTable read_csv_table(const std::filesystem::path& file, const std::vector<std::string>& numeric_columns,
                        const std::vector<std::string>& text_columns = {});

}  // namespace starling::report
