#include "starling/report/csv_reader.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "starling/common/errors.hpp"

namespace starling::report {

namespace {

void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

/// Reads one line; `cut` is set when it ended at the end of the file without a line break.
bool read_line(std::ifstream& in, std::string& line, bool& cut) {
  if (!std::getline(in, line)) return false;
  cut = in.eof();
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace

bool parse_run_number(std::string_view s, double& v) {
  if (s == "inf") return v = std::numeric_limits<double>::infinity(), true;
  if (s == "-inf") return v = -std::numeric_limits<double>::infinity(), true;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  // from_chars also reads "nan" and "infinity": the writer never does, so they are refused.
  return !s.empty() && ec == std::errc() && end == s.data() + s.size() && std::isfinite(v);
}

CsvReader::CsvReader(std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)), in_(file_, std::ios::binary) {
  if (!in_) throw InputError(file_.string() + ": cannot read (is this a run directory written by `starling run`?)");
  bool cut = false;
  if (!read_line(in_, text_, cut) || text_.empty()) fail("empty file, expected a header line");
  if (cut) fail("the header has no line end (the file was cut short)");
  split(text_, fields_);
  width_ = fields_.size();
  header_.assign(fields_.begin(), fields_.end());
  for (const auto& c : columns_) {
    std::size_t k = 0;
    while (k < width_ && fields_[k] != c) ++k;
    if (k == width_) fail("missing column \"" + c + "\" (header: " + text_ + ")");
    index_.push_back(k);
  }
}

bool CsvReader::next() {
  bool cut = false;
  do {
    if (!read_line(in_, text_, cut)) return false;
    ++line_;
  } while (text_.empty() && !cut);  // a blank line is harmless
  if (cut) {
    if (text_.empty()) return false;
    fail("the last line has no line end (the file was cut short)");
  }
  split(text_, fields_);
  if (fields_.size() != width_)
    fail("expected " + std::to_string(width_) + " fields, found " + std::to_string(fields_.size()));
  return true;
}

double CsvReader::number(std::size_t k) const {
  double v = 0;
  if (!parse_run_number(fields_[index_[k]], v))
    fail("column \"" + columns_[k] + "\": expected a number, found \"" + std::string(fields_[index_[k]]) + "\"");
  return v;
}

void CsvReader::fail(const std::string& what) const {
  throw InputError(file_.string() + ":" + std::to_string(line_) + ": " + what);
}

}  // namespace starling::report
