#include "starling/report/csv_table.hpp"

#include <cassert>

#include "starling/report/csv_reader.hpp"

namespace starling::report {

const std::vector<double>& CsvTable::num(const std::string& name) const {
  for (const auto& [n, c] : numeric_)
    if (n == name) return c;
  assert(false && "numeric column not requested");
  static const std::vector<double> none;
  return none;
}

const std::vector<std::string>& CsvTable::text(const std::string& name) const {
  for (const auto& [n, c] : text_)
    if (n == name) return c;
  assert(false && "text column not requested");
  static const std::vector<std::string> none;
  return none;
}

CsvTable read_csv_table(const std::filesystem::path& file, const std::vector<std::string>& numeric_columns,
                        const std::vector<std::string>& text_columns) {
  std::vector<std::string> columns = numeric_columns;
  columns.insert(columns.end(), text_columns.begin(), text_columns.end());
  CsvReader in(file, columns);
  CsvTable t;
  for (const auto& c : numeric_columns) t.numeric_.emplace_back(c, std::vector<double>{});
  for (const auto& c : text_columns) t.text_.emplace_back(c, std::vector<std::string>{});
  const std::size_t n = numeric_columns.size();
  while (in.next()) {
    for (std::size_t k = 0; k < n; ++k) t.numeric_[k].second.push_back(in.number(k));
    for (std::size_t k = 0; k < text_columns.size(); ++k) t.text_[k].second.emplace_back(in.text(n + k));
    ++t.rows_;
  }
  return t;
}

}  // namespace starling::report
