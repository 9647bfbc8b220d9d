// End-to-end `starling view`: one self-contained HTML file (three.js inlined,
// nothing fetched), the size of a shipped 50-UAV run, --every thinning, and bad
// run directories refused with exit 2 and a message naming file and line.
// What the page shows is checked in a browser by tests/browser/view_page_test.js.

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

#ifdef STARLING_HAVE_RENDER

std::filesystem::path short_run(const std::filesystem::path& dir) {
  const auto r = run_cli({"run", source_path("tests/data/view/shapes.yaml").string(), "--out", dir.string(),
                          "--quiet", "--threads", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

using View = test::RendererTest;  // skipped if the executable under test cannot render

TEST_F(View, WritesOneSelfContainedHtmlFile) {
  const auto dir = scratch_dir();
  const auto run = short_run(dir / "run");
  const auto r = run_cli({"view", run.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("61 of 61 samples, every 1"), std::string::npos) << r.output;
  const std::string html = read_text(run / "view.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos) << "three.js is not inlined";
  EXPECT_NE(html.find("OrbitControls"), std::string::npos);
  EXPECT_NE(html.find("\"scenario\":\"view_shapes\""), std::string::npos);
  EXPECT_EQ(html.find("{{include"), std::string::npos) << "a template marker was left";
  EXPECT_EQ(html.find("{{data}}"), std::string::npos) << "a template marker was left";
  // Nothing loaded from elsewhere: no src/href attributes at all.
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(<(script|link|img|iframe)[^>]*\s(src|href)=)")));
}

TEST_F(View, EveryThinsTheSamples) {
  const auto dir = scratch_dir();
  const auto run = short_run(dir / "run");
  const auto out = dir / "thin.html";
  const auto r = run_cli({"view", run.string(), "--out", out.string(), "--every", "10"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("7 of 61 samples, every 10"), std::string::npos) << r.output;
  ASSERT_EQ(run_cli({"view", run.string(), "--quiet"}).exit_code, 0);
  EXPECT_LT(std::filesystem::file_size(out), std::filesystem::file_size(run / "view.html"));
  EXPECT_EQ(run_cli({"view", run.string(), "--every", "0"}).exit_code, 2);
}

TEST_F(View, AFiftyUavFortySecondRunMakesAFileUnderTenMegabytes) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run_cli({"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", (dir / "run").string(),
                     "--quiet", "--threads", "2"})
                .exit_code,
            0);
  const auto out = dir / "view.html";
  const auto r = run_cli({"view", (dir / "run").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("401 of 401 samples, every 1"), std::string::npos) << r.output;
  EXPECT_LT(std::filesystem::file_size(out), 10u * 1000 * 1000);
}

TEST_F(View, RefusesABadRunDirectoryNamingTheFileAndLine) {
  const auto dir = scratch_dir();
  const auto run = short_run(dir / "run");
  {
    std::string csv = read_text(run / "trajectory.csv");
    std::size_t line_start = 0;
    for (int k = 0; k < 4; ++k) line_start = csv.find('\n', line_start) + 1;  // line 5
    const std::size_t comma = csv.find(',', csv.find(',', line_start) + 1);    // after t and id: x
    csv.replace(comma + 1, csv.find(',', comma + 1) - comma - 1, "north");
    std::ofstream(run / "trajectory.csv", std::ios::binary) << csv;
  }
  const auto r = run_cli({"view", run.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("trajectory.csv:5: column \"x\": expected a number, found \"north\""), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(run / "view.html"));

  std::filesystem::remove(run / "metrics.csv");
  const auto missing = run_cli({"view", run.string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("metrics.csv: cannot read"), std::string::npos) << missing.output;

  const auto none = run_cli({"view", (dir / "nothing").string()});
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.output.find("not a directory"), std::string::npos) << none.output;
}

#endif

}  // namespace
}  // namespace starling
