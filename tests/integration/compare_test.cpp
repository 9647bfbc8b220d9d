// End-to-end `starling compare`: a short scenario with two seeds per
// controller; the report's tables hold the numbers of the runs' summary.json
// files, the report is byte-identical when regenerated, and bad options are
// refused before anything runs.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "paper/paper_claims.hpp"
#include "starling/report/run_stats.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_json;
using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

const std::vector<std::string> kControllers = {"starling", "olfati_saber"};

std::vector<std::string> compare_args(const std::filesystem::path& out) {
  // 8 s is long enough for the swarm to reach the first obstacles (an avoidance window exists).
  return {"compare",      source_path("scenarios/obstacle_dense.yaml").string(),
          "--seeds",      "2",
          "--out",        out.string(),
          "--jobs",       "2",
          "--size",       "600x400",
          "--quiet",      "--set",
          "duration=8",   "--set",
          "swarm.count=8"};
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  std::getline(ss, cell, '|');  // before the first bar
  while (std::getline(ss, cell, '|')) {
    const auto b = cell.find_first_not_of(' '), e = cell.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

/// The markdown table whose header row starts with `header_prefix`: rows by their first cell.
std::map<std::string, std::vector<std::string>> table(const std::string& md, const std::string& header_prefix,
                                                      std::vector<std::string>* header = nullptr) {
  std::map<std::string, std::vector<std::string>> rows;
  std::stringstream ss(md);
  std::string line;
  while (std::getline(ss, line))
    if (line.rfind(header_prefix, 0) == 0) break;
  if (header) *header = cells(line);
  std::getline(ss, line);  // |---|
  while (std::getline(ss, line) && line.rfind("|", 0) == 0) {
    auto c = cells(line);
    rows[c[0]] = c;
  }
  return rows;
}

std::string row_label(const report::MetricDef& m) {
  return std::string(m.label) + (m.unit().empty() ? "" : " (" + std::string(m.unit()) + ")");
}

double summary_value(const nlohmann::json& j, std::string_view key) {
  const nlohmann::json* node = &j;
  std::stringstream ss{std::string(key)};
  for (std::string part; std::getline(ss, part, '.');) node = &(*node)[part];
  return node->is_null() ? NAN : node->get<double>();
}

TEST(Compare, ReportTablesHoldTheRunsSummaryNumbers) {
  const auto out = scratch_dir() / "cmp";
  const auto r = run_cli(compare_args(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"report.md", "report.html"}) ASSERT_TRUE(std::filesystem::exists(out / f)) << f;
  const std::string md = read_text(out / "report.md");

  std::vector<std::string> run_header;
  const auto per_run = table(md, "| metric | starling s1", &run_header);
  ASSERT_EQ(run_header.size(), 5u) << "metric + 2 controllers x 2 seeds";
  std::vector<std::string> agg_header;
  const auto aggregate = table(md, "| metric | starling", &agg_header);
  ASSERT_EQ(agg_header.size(), 7u) << "metric + 2 controllers x (mean, min, max)";

  for (const report::MetricDef& m : report::metric_defs()) {
    if (!m.from_summary) continue;
    const std::string label = row_label(m);
    ASSERT_TRUE(per_run.count(label)) << label;
    ASSERT_TRUE(aggregate.count(label)) << label;
    const double unit = std::pow(10.0, -m.decimals);
    for (std::size_t c = 0; c < kControllers.size(); ++c) {
      double sum = 0, lo = INFINITY, hi = -INFINITY;
      for (int seed = 1; seed <= 2; ++seed) {
        const auto summary =
            read_json(out / "runs" / kControllers[c] / ("seed_" + std::to_string(seed)) / "summary.json");
        EXPECT_EQ(summary["controller"], kControllers[c]);
        EXPECT_EQ(summary["seed"], seed);
        const double v = summary_value(summary, m.key);
        ASSERT_TRUE(std::isfinite(v)) << m.key;
        const std::string cell = per_run.at(label)[1 + c * 2 + (seed - 1)];
        EXPECT_NEAR(std::stod(cell), v, 0.5 * unit + 1e-12) << label << " " << kControllers[c] << " seed " << seed;
        sum += v, lo = std::min(lo, v), hi = std::max(hi, v);
      }
      const auto& row = aggregate.at(label);
      const double mean_unit = std::pow(10.0, -(m.decimals == 0 ? 1 : m.decimals));
      EXPECT_NEAR(std::stod(row[1 + 3 * c]), sum / 2, 0.5 * mean_unit + 1e-12) << label << " mean";
      EXPECT_NEAR(std::stod(row[2 + 3 * c]), lo, 0.5 * unit + 1e-12) << label << " min";
      EXPECT_NEAR(std::stod(row[3 + 3 * c]), hi, 0.5 * unit + 1e-12) << label << " max";
    }
  }

  // One sentence per claim 1-4, each with a computed verdict.
  for (int k = 1; k <= 4; ++k) EXPECT_NE(md.find("- Claim " + std::to_string(k) + " ("), std::string::npos) << k;
  // Every figure is linked relatively and exists; the HTML embeds them.
  const std::string html = read_text(out / "report.html");
  for (const char* f :
       {"paths_3d", "paths_xy", "states", "order", "tracking", "safety", "obstacle_distance", "patterns"}) {
    EXPECT_NE(md.find(std::string("](figures/") + f + ".png)"), std::string::npos) << f;
    EXPECT_TRUE(std::filesystem::exists(out / "figures" / (std::string(f) + ".png"))) << f;
  }
  EXPECT_EQ(html.find("src=\"figures/"), std::string::npos) << "self-contained: no links to figure files";
  std::size_t embedded = 0;
  for (std::size_t p = 0; (p = html.find("data:image/png;base64,", p)) != std::string::npos; ++p) ++embedded;
  EXPECT_EQ(embedded, 8u);

  // Same inputs, same report: regenerate in place and compare byte for byte.
  std::vector<std::string> again = compare_args(out);
  again.push_back("--force");
  const auto r2 = run_cli(again);
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(read_text(out / "report.md"), md);
}

TEST(Compare, RefusesBadOptionsBeforeRunningAnything) {
  const auto dir = scratch_dir();
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"compare",   source_path("scenarios/obstacle_dense.yaml").string(),
                                  "--out",     (dir / "out").string(),
                                  "--quiet",   "--set",
                                  "duration=1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return run_cli(a);
  };
  auto same = with({"--controllers", "starling,starling"});
  EXPECT_EQ(same.exit_code, 2) << same.output;
  EXPECT_NE(same.output.find("two different controller types"), std::string::npos) << same.output;
  auto unknown = with({"--controllers", "starling,nope"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("controller.type"), std::string::npos) << unknown.output;
  auto bad_set = with({"--set", "swarm.count=0"});
  EXPECT_EQ(bad_set.exit_code, 2) << bad_set.output;
  auto one = with({"--controllers", "starling"});
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "nothing written for bad input";
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST(Compare, ClaimsAgreeWithThePaperTestsJudge) {
  // The paper tests (tests/paper) get their runs from a sweep and judge them with their
  // judge; on the same configuration they must give compare's sentence for every claim.
  const auto dir = scratch_dir();
  const auto r = run_cli(compare_args(dir / "cmp"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_text(dir / "cmp" / "report.md");
  const paper::Comparison runs =
      paper::sweep_comparison(dir / "paper", "obstacle_dense", {{"duration", "8"}, {"swarm.count", "8"}}, {1, 2});
  ASSERT_EQ(runs.starling.size(), 2u);
  ASSERT_EQ(runs.baseline.size(), 2u);
  const Scenario scenario = test::shipped_scenario("obstacle_dense", {"duration=8", "swarm.count=8"});
  const std::vector<report::Claim> claims = paper::judge(runs.starling, runs.baseline, scenario);
  ASSERT_EQ(claims.size(), 4u);
  for (const report::Claim& c : claims) EXPECT_NE(md.find("- " + c.sentence + "\n"), std::string::npos) << c.sentence;
}

}  // namespace
}  // namespace starling
