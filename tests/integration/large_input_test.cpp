// Large inputs: the largest swarm a scenario may ask for (swarm.count's upper
// bound, 100,000 UAVs) among 10,000 obstacles runs a few steps within a bounded
// amount of memory, instead of exhausting the machine. The scenario is written
// here, not shipped: a field of thin tall cylinders on a jittered grid.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <fstream>
#include <random>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_json;
using test::run_cli;
using test::scratch_dir;
namespace fs = std::filesystem;

constexpr int kUavs = 100000;
constexpr int kObstacles = 10000;
// Twice what the run needs on the reference machine, a sixth of its 24 GiB:
// a per-UAV or per-obstacle blow-up (a dense table, a copy per neighbour) fails it.
constexpr long kMaxResidentKiB = 4L * 1024 * 1024;

fs::path write_large_scenario(const fs::path& dir) {
  const fs::path file = dir / "large.yaml";
  std::ofstream out(file);
  out << "name: large\nseed: 1\ndt: 0.025\nduration: 0.05\n"
         "swarm:\n  count: "
      << kUavs
      << "\n  init: {x: [-400, 0], y: [-200, 200], h: [20, 300], speed: [8, 10], climb_rate: [0, 0], "
         "heading: [-0.3, 0.3]}\n"
         "controller: {type: starling}\n"
         "leader: {start: [-200, 0, 150], velocity: [9, 0, 0]}\n"
         "obstacles:\n";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-5.0, 5.0);
  for (int i = 0; i < kObstacles; ++i) {
    const double x = 50.0 + 40.0 * (i % 100) + jitter(rng);
    const double y = -2000.0 + 40.0 * (i / 100) + jitter(rng);
    out << "  - {shape: cylinder, center: [" << x << ", " << y << "], radius: 3, z: [-50, 400]}\n";
  }
  return file;
}

TEST(LargeInputs, HundredThousandUavsAmongTenThousandObstaclesRunWithinBoundedMemory) {
  if (test::exe_sanitized()) GTEST_SKIP() << "a sanitizer's shadow memory makes the resident size meaningless";
  const fs::path dir = scratch_dir("large");
  const fs::path scenario = write_large_scenario(dir);
  const auto r = run_cli({"run", scenario.string(), "--out", (dir / "out").string(), "--threads", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = read_json(dir / "out" / "summary.json");
  EXPECT_EQ(summary["steps"].get<int>(), 2) << summary.dump();

  rusage usage{};
  ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, kMaxResidentKiB) << "peak resident size of the run, KiB";
  RecordProperty("peak_resident_kib", static_cast<int>(usage.ru_maxrss));
}

}  // namespace
}  // namespace starling
