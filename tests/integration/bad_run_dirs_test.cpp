// Run directories as input: every reader of them (`plot`, and `render` where the
// renderer is built; `compare` reads its runs back through plot's reader) must
// refuse a truncated, mangled or foreign directory with the file and line and
// exit code 2, never crash or hang, and must tolerate unknown extra columns.
// Each case records a short run and mangles it one way.

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;
namespace fs = std::filesystem;

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// Replaces field `column` (0-based) of line `line` (1-based) of `file`.
void set_cell(const fs::path& file, std::size_t line, std::size_t column, const std::string& value) {
  auto lines = lines_of(read_text(file));
  std::vector<std::string> cells;
  std::istringstream in(lines.at(line - 1));
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  cells.at(column) = value;
  std::string row;
  for (std::size_t k = 0; k < cells.size(); ++k) row += (k ? "," : "") + cells[k];
  lines[line - 1] = row;
  write_text(file, joined(lines));
}

struct Case {
  const char* name;
  std::function<void(const fs::path&)> mangle;
  /// What the message must contain; its own `file:line` (computed from the mangled directory).
  std::function<std::string(const fs::path&)> expected;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"TruncatedLastLine",
       [](const fs::path& d) {
         std::string t = read_text(d / "trajectory.csv");
         write_text(d / "trajectory.csv", t.substr(0, t.size() - 4));  // cut in the middle of the last row
       },
       [](const fs::path& d) {
         return (d / "trajectory.csv").string() + ":" + std::to_string(lines_of(read_text(d / "trajectory.csv")).size()) +
                ": the last line has no line end";
       }},
      {"MissingColumn",
       [](const fs::path& d) {
         auto lines = lines_of(read_text(d / "metrics.csv"));
         lines[0].replace(lines[0].find(",order,"), 7, ",ordre,");
         write_text(d / "metrics.csv", joined(lines));
       },
       [](const fs::path& d) { return (d / "metrics.csv").string() + ":1: missing column \"order\""; }},
      {"MissingLastColumn",  // every reader requires every column of the schema, not only those it draws
       [](const fs::path& d) {
         auto lines = lines_of(read_text(d / "leader.csv"));
         lines[0].replace(lines[0].rfind(",vh"), 3, ",vz");
         write_text(d / "leader.csv", joined(lines));
       },
       [](const fs::path& d) { return (d / "leader.csv").string() + ":1: missing column \"vh\""; }},
      {"MissingFile", [](const fs::path& d) { fs::remove(d / "obstacles.csv"); },
       [](const fs::path& d) { return (d / "obstacles.csv").string() + ": cannot read"; }},
      {"MissingCell",
       [](const fs::path& d) {
         auto lines = lines_of(read_text(d / "leader.csv"));
         lines[2] = lines[2].substr(0, lines[2].rfind(','));
         write_text(d / "leader.csv", joined(lines));
       },
       [](const fs::path& d) { return (d / "leader.csv").string() + ":3: expected 7 fields, found 6"; }},
      {"NonNumericCell",
       [](const fs::path& d) { set_cell(d / "leader.csv", 3, 1, "12.5m"); },
       [](const fs::path& d) {
         return (d / "leader.csv").string() + ":3: column \"x\": expected a number, found \"12.5m\"";
       }},
      {"NaN",
       [](const fs::path& d) { set_cell(d / "trajectory.csv", 2, 5, "nan"); },
       [](const fs::path& d) {
         return (d / "trajectory.csv").string() + ":2: column \"psi\": expected a number, found \"nan\"";
       }},
      {"OtherFormatVersion",
       [](const fs::path& d) {
         std::string s = read_text(d / "summary.json");
         s.replace(s.find("\"format_version\": 1"), 19, "\"format_version\": 2");
         write_text(d / "summary.json", s);
       },
       [](const fs::path& d) {
         return (d / "summary.json").string() + ": field \"format_version\": expected 1 (the run-directory format "
                                                "this build reads), found 2";
       }},
      {"EmptyCsv", [](const fs::path& d) { write_text(d / "obstacles.csv", ""); },
       [](const fs::path& d) { return (d / "obstacles.csv").string() + ":1: empty file, expected a header line"; }},
      {"OverflowingNumberInSummary",  // found by run_dir_reader_fuzz: nlohmann throws out_of_range, not parse_error
       [](const fs::path& d) {
         std::string s = read_text(d / "summary.json");
         s.insert(s.find('{') + 1, "\"huge\": 1e99999,");
         write_text(d / "summary.json", s);
       },
       [](const fs::path& d) { return (d / "summary.json").string() + ": not valid JSON"; }},
      {"EmptySummary", [](const fs::path& d) { write_text(d / "summary.json", ""); },
       [](const fs::path& d) { return (d / "summary.json").string() + ":1: empty file, expected a JSON object"; }},
  };
  return all;
}

/// A short run with obstacles (obstacles.csv has rows) recorded into `dir`.
fs::path record_run(const fs::path& dir) {
  const auto r = run_cli({"run", source_path("scenarios/static_and_dynamic.yaml").string(), "--out", dir.string(),
                          "--quiet", "--threads", "1", "--set", "duration=1", "--set", "swarm.count=4"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

/// The commands that read a run directory, with the arguments that send their outputs elsewhere.
std::vector<std::string> reader_args(const std::string& reader, const fs::path& run, const fs::path& out) {
  if (reader == "plot") return {"plot", run.string(), "--out", out.string(), "--size", "320x200", "--quiet"};
  return {"render", run.string(), "--out", out.string(), "--size", "64x36", "--quiet"};
}

std::vector<std::string> readers() {
#ifdef STARLING_HAVE_RENDER
  return {"plot", "render"};
#else
  return {"plot"};
#endif
}

class BadRunDirs : public ::testing::TestWithParam<std::tuple<std::string, std::size_t>> {};

TEST_P(BadRunDirs, AreRefusedWithFileAndLineAndExitCode2) {
  const auto& [reader, index] = GetParam();
  if (reader == "render" && !test::exe_renders()) GTEST_SKIP() << "the executable under test cannot render";
  const Case& c = cases()[index];
  const fs::path dir = scratch_dir();
  record_run(dir / "run");
  c.mangle(dir / "run");
  const auto r = run_cli(reader_args(reader, dir / "run", dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: " + c.expected(dir / "run")), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Readers, BadRunDirs,
                         ::testing::Combine(::testing::ValuesIn(readers()), ::testing::Range<std::size_t>(0, cases().size())),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + cases()[std::get<1>(info.param)].name;
                         });

class ExtraColumns : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtraColumns, AreTolerated) {
  // A later format version may add columns at the end of any CSV file.
  if (GetParam() == "render" && !test::exe_renders()) GTEST_SKIP() << "the executable under test cannot render";
  const fs::path dir = scratch_dir();
  record_run(dir / "run");
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv"}) {
    auto lines = lines_of(read_text(dir / "run" / f));
    lines[0] += ",added_later";
    for (std::size_t k = 1; k < lines.size(); ++k) lines[k] += ",0";
    write_text(dir / "run" / f, joined(lines));
  }
  const auto r = run_cli(reader_args(GetParam(), dir / "run", dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Readers, ExtraColumns, ::testing::ValuesIn(readers()));

}  // namespace
}  // namespace starling
