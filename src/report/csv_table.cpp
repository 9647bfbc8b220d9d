#include "starling/report/csv_table.hpp"

#include <cassert>
#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>

#include "starling/common/errors.hpp"

namespace starling::report {

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

bool parse_number(std::string_view s, double& v) {
  if (s == "inf") return v = std::numeric_limits<double>::infinity(), true;
  if (s == "-inf") return v = -std::numeric_limits<double>::infinity(), true;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

}  // namespace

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
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read (is this a run directory written by `starling run`?)");
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw InputError(file.string() + ":1: empty file, expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string_view> header = split(line);

  auto index_of = [&](const std::string& name) -> std::size_t {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return k;
    throw InputError(file.string() + ":1: missing column \"" + name + "\" (header: " + line + ")");
  };
  CsvTable t;
  std::vector<std::size_t> num_index, text_index;
  for (const auto& c : numeric_columns) {
    num_index.push_back(index_of(c));
    t.numeric_.emplace_back(c, std::vector<double>{});
  }
  for (const auto& c : text_columns) {
    text_index.push_back(index_of(c));
    t.text_.emplace_back(c, std::vector<std::string>{});
  }

  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;  // a trailing blank line is harmless
    const std::vector<std::string_view> fields = split(line);
    if (fields.size() != header.size()) {
      std::ostringstream msg;
      msg << file.string() << ":" << line_no << ": expected " << header.size() << " fields, found " << fields.size();
      throw InputError(msg.str());
    }
    for (std::size_t k = 0; k < num_index.size(); ++k) {
      double v = 0;
      if (!parse_number(fields[num_index[k]], v)) {
        std::ostringstream msg;
        msg << file.string() << ":" << line_no << ": column \"" << numeric_columns[k]
            << "\": expected a number, found \"" << fields[num_index[k]] << "\"";
        throw InputError(msg.str());
      }
      t.numeric_[k].second.push_back(v);
    }
    for (std::size_t k = 0; k < text_index.size(); ++k) t.text_[k].second.emplace_back(fields[text_index[k]]);
    ++t.rows_;
  }
  return t;
}

}  // namespace starling::report
