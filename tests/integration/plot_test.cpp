// End-to-end `starling plot`: every figure of a short recorded run exists,
// decodes, has the requested size and is not blank; bad run directories and a
// missing gnuplot are refused with messages that say what is wrong.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "starling/report/figures.hpp"
#include "support/test_support.hpp"

// stb_image's implementation, private to this file (static) and without our warnings.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

/// A 3-second run of the scenario with moving and static obstacles (swept paths get drawn).
std::filesystem::path record_short_run(const std::filesystem::path& dir) {
  const auto r = run_cli({"run", source_path("scenarios/static_and_dynamic.yaml").string(), "--out", dir.string(),
                          "--quiet", "--threads", "2", "--set", "duration=3", "--set", "swarm.count=8"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

struct Decoded {
  int width = 0, height = 0;
  std::size_t colours = 0;  ///< distinct RGB values
  double non_white = 0;     ///< fraction of pixels that are not white
};

Decoded decode(const std::filesystem::path& png) {
  Decoded d;
  int n = 0;
  unsigned char* px = stbi_load(png.c_str(), &d.width, &d.height, &n, 3);
  if (!px) return Decoded{};
  std::set<unsigned> colours;
  std::size_t non_white = 0;
  const std::size_t count = static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height);
  for (std::size_t k = 0; k < count; ++k) {
    const unsigned rgb = (px[3 * k] << 16) | (px[3 * k + 1] << 8) | px[3 * k + 2];
    colours.insert(rgb);
    non_white += rgb != 0xffffffu;
  }
  stbi_image_free(px);
  d.colours = colours.size();
  d.non_white = static_cast<double>(non_white) / static_cast<double>(count);
  return d;
}

TEST(Plot, WritesEveryFigureAsADecodablePngOfTheRequestedSize) {
  const auto dir = scratch_dir();
  const auto run = record_short_run(dir / "run");
  const auto r = run_cli({"plot", run.string(), "--size", "640x400", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(report::figure_list().size(), 8u);
  for (const report::FigureInfo& f : report::figure_list()) {
    const auto png = run / "plots" / (std::string(f.name) + ".png");
    ASSERT_TRUE(std::filesystem::exists(png)) << png;
    const Decoded d = decode(png);
    EXPECT_EQ(d.width, 640) << f.name;
    EXPECT_EQ(d.height, 400) << f.name;
    // Axes, text, curves and fills: a drawn figure has many colours; a blank one has one.
    EXPECT_GE(d.colours, 8u) << f.name;
    EXPECT_GT(d.non_white, 0.01) << f.name;
  }
  // Nothing but the figures is left behind (the scratch directory is removed).
  std::size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(run / "plots")) {
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
    ++entries;
  }
  EXPECT_EQ(entries, report::figure_list().size());
}

TEST(Plot, DefaultSizeAndOutputDirectoryOption) {
  const auto dir = scratch_dir();
  const auto run = record_short_run(dir / "run");
  const auto r = run_cli({"plot", run.string(), "--out", (dir / "figs").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Decoded d = decode(dir / "figs" / "order.png");
  EXPECT_EQ(d.width, 1200);
  EXPECT_EQ(d.height, 750);
}

TEST(Plot, RefusesADirectoryThatIsNotARun) {
  const auto dir = scratch_dir();
  const auto r = run_cli({"plot", dir.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("summary.json: cannot read"), std::string::npos) << r.output;
  const auto missing = run_cli({"plot", (dir / "nope").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("not a directory"), std::string::npos) << missing.output;
}

TEST(Plot, NamesTheFileAndLineOfAMalformedRow) {
  const auto dir = scratch_dir();
  const auto run = record_short_run(dir / "run");
  // Replace the third line of metrics.csv with a row whose first field is not a number.
  std::string text = read_text(run / "metrics.csv");
  std::size_t pos = 0;
  for (int k = 0; k < 2; ++k) pos = text.find('\n', pos) + 1;
  text.replace(pos, text.find(',', pos) - pos, "x1");
  std::ofstream(run / "metrics.csv", std::ios::binary | std::ios::trunc) << text;
  const auto r = run_cli({"plot", run.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("metrics.csv:3: column \"t\": expected a number, found \"x1\""), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(run / "plots")) << "nothing is drawn from a bad run";
}

TEST(Plot, BadSizeIsRefused) {
  const auto dir = scratch_dir();
  const auto r = run_cli({"plot", dir.string(), "--size", "64x"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("expected WIDTHxHEIGHT"), std::string::npos) << r.output;
}

TEST(Plot, MissingGnuplotSaysWhichPackageToInstall) {
  const auto dir = scratch_dir();
  const auto run = record_short_run(dir / "run");
  ::setenv("STARLING_GNUPLOT", (dir / "no-such-gnuplot").c_str(), 1);
  const auto r = run_cli({"plot", run.string()});
  ::unsetenv("STARLING_GNUPLOT");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("gnuplot-nox"), std::string::npos) << r.output;
}

TEST(Plot, GnuplotFailureReportsItsStderrAndLeavesNoFigure) {
  const auto dir = scratch_dir();
  const auto run = record_short_run(dir / "run");
  // A stand-in gnuplot that fails the way a broken script would.
  const auto fake = dir / "fake-gnuplot";
  std::ofstream(fake) << "#!/bin/sh\necho 'line 3: unexpected token' >&2\nexit 1\n";
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  ::setenv("STARLING_GNUPLOT", fake.c_str(), 1);
  const auto r = run_cli({"plot", run.string()});
  ::unsetenv("STARLING_GNUPLOT");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("gnuplot failed on"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 3: unexpected token"), std::string::npos) << r.output;
  for (const auto& e : std::filesystem::directory_iterator(run / "plots"))
    EXPECT_NE(e.path().extension(), ".png") << e.path();
}

}  // namespace
}  // namespace starling
