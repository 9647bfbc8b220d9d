// End-to-end `starling sweep`: a 2 controllers x 2 grid values x 3 seeds sweep
// on a short scenario (row count, canonical order, aggregates recomputed here
// from runs.csv, identical files for --jobs 1 and 2), resume after SIGTERM,
// and refusals of bad input before any run.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <fstream>
#include <thread>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_csv;
using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

/// A sweep file over the shipped dynamic_threat scenario, shortened.
std::filesystem::path write_sweep(const std::filesystem::path& dir, int seeds, double duration) {
  const auto file = dir / "sweep.yaml";
  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                      << "controllers: [starling, olfati_saber]\n"
                      << "seeds: " << seeds << "\n"
                      << "grid:\n  swarm.count: [4, 6]\n"
                      << "set: {duration: " << duration << "}\n";
  return file;
}

double number(const std::string& cell) { return std::stod(cell); }

TEST(SweepCommand, TwoByTwoByThreeSeedsTablesAndAggregates) {
  const auto dir = scratch_dir();
  const auto sweep = write_sweep(dir, 3, 2.0);
  const auto out = dir / "out1";
  const auto r = run_cli({"sweep", sweep.string(), "--out", out.string(), "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("12/12 runs"), std::string::npos) << r.output;  // the progress bar's last line
  for (const char* f : {"runs.csv", "aggregate.csv", "timing.csv", "sweep.yaml"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  EXPECT_EQ(read_text(out / "sweep.yaml"), read_text(sweep));

  const auto runs = read_csv(out / "runs.csv");
  ASSERT_EQ(runs.rows.size(), 12u);
  const std::vector<std::string> first = {"scenario", "controller", "swarm.count", "seed", "run_id", "status", "success"};
  ASSERT_GE(runs.header.size(), first.size());
  EXPECT_EQ(std::vector<std::string>(runs.header.begin(), runs.header.begin() + 7), first);
  EXPECT_EQ(runs.header.back(), "message");
  const int c_controller = runs.column("controller"), c_count = runs.column("swarm.count"), c_seed = runs.column("seed");
  for (std::size_t i = 0; i < 12; ++i) {
    // Canonical order: controller, then grid value, then seed.
    EXPECT_EQ(runs.rows[i][c_controller], i < 6 ? "starling" : "olfati_saber") << i;
    EXPECT_EQ(runs.rows[i][c_count], (i / 3) % 2 == 0 ? "4" : "6") << i;
    EXPECT_EQ(runs.rows[i][c_seed], std::to_string(i % 3 + 1)) << i;
    EXPECT_EQ(runs.rows[i][runs.column("status")], "complete");
    EXPECT_EQ(runs.rows[i][runs.column("uav_count")], runs.rows[i][c_count]);
  }

  // Aggregates recomputed from runs.csv: mean, sample std, t(0.975, 2) interval, success rate.
  const auto agg = read_csv(out / "aggregate.csv");
  ASSERT_EQ(agg.rows.size(), 4u);
  const double t2 = 0.95 / std::sqrt(2 * 0.975 * 0.025);  // t(0.975, 2), closed form
  for (std::size_t g = 0; g < 4; ++g) {
    const auto& row = agg.rows[g];
    EXPECT_EQ(row[agg.column("controller")], runs.rows[3 * g][c_controller]);
    EXPECT_EQ(row[agg.column("swarm.count")], runs.rows[3 * g][c_count]);
    EXPECT_EQ(row[agg.column("runs")], "3");
    EXPECT_EQ(row[agg.column("complete")], "3");
    int successes = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& run = runs.rows[3 * g + k];
      const bool success = number(run[runs.column("safety.min")]) == 1.0 &&
                           number(run[runs.column("contacts.uav_contact_steps")]) == 0.0;
      EXPECT_EQ(run[runs.column("success")], success ? "1" : "0");
      successes += success;
    }
    EXPECT_EQ(row[agg.column("successes")], std::to_string(successes));
    EXPECT_DOUBLE_EQ(number(row[agg.column("success_rate")]), successes / 3.0);
    for (const char* figure : {"safety.min", "order.mean", "min_obstacle_clearance.min", "final.tracking_error",
                               "tracking_error.mean", "limit_hits.speed"}) {
      std::vector<double> v;
      for (std::size_t k = 0; k < 3; ++k) v.push_back(number(runs.rows[3 * g + k][runs.column(figure)]));
      const double mean = (v[0] + v[1] + v[2]) / 3.0;
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      const double sd = std::sqrt(ss / 2.0), half = t2 * sd / std::sqrt(3.0);
      const std::string f = figure;
      const double tol = 1e-12 * std::max(1.0, std::fabs(mean));
      EXPECT_EQ(row[agg.column(f + ".n")], "3") << f;
      EXPECT_NEAR(number(row[agg.column(f + ".mean")]), mean, tol) << f;
      EXPECT_NEAR(number(row[agg.column(f + ".std")]), sd, tol) << f;
      EXPECT_NEAR(number(row[agg.column(f + ".ci_low")]), mean - half, tol) << f;
      EXPECT_NEAR(number(row[agg.column(f + ".ci_high")]), mean + half, tol) << f;
    }
  }

  // Two worker threads: the same bytes.
  const auto out2 = dir / "out2";
  const auto r2 = run_cli({"sweep", sweep.string(), "--out", out2.string(), "--jobs", "2", "--quiet", "--no-plots"});
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(read_text(out / "runs.csv"), read_text(out2 / "runs.csv"));
  EXPECT_EQ(read_text(out / "aggregate.csv"), read_text(out2 / "aggregate.csv"));
  EXPECT_EQ(read_csv(out2 / "timing.csv").rows.size(), 12u);
  EXPECT_FALSE(std::filesystem::exists(out2 / "plots"));

  // Plots, one figure per grid key, when gnuplot is installed.
  if (std::system("gnuplot --version > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(std::filesystem::exists(out / "plots" / "dynamic_threat__swarm.count.png")) << r.output;
  }
  // No partial file anywhere.
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".partial") << e.path();

  // Restarted on a finished sweep: everything is resumed, the files are the same.
  const auto again = run_cli({"sweep", sweep.string(), "--out", out2.string(), "--quiet", "--no-plots"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_text(out / "runs.csv"), read_text(out2 / "runs.csv"));
}

TEST(SweepCommand, KilledAndRestartedGivesTheSameFiles) {
  const auto dir = scratch_dir();
  const auto sweep = write_sweep(dir, 6, 6.0);  // 24 runs: long enough to be killed part way
  const auto whole = dir / "whole", resumed = dir / "resumed";
  const auto r = run_cli({"sweep", sweep.string(), "--out", whole.string(), "--jobs", "2", "--quiet", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;

  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDERR_FILENO);
    execl(test::starling_exe(), test::starling_exe(), "sweep", sweep.c_str(), "--out", resumed.c_str(), "--jobs", "1", "--no-plots",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few rows are stored.
  auto stored = [&] {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(resumed / "runs", ec))
      n += e.path().extension() == ".json";
    return n;
  };
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (stored() < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << "the sweep finished before it could be interrupted";
  const std::size_t kept = stored();
  EXPECT_GE(kept, 3u);
  EXPECT_LT(kept, 24u);
  EXPECT_FALSE(std::filesystem::exists(resumed / "runs.csv"));  // no tables from an unfinished sweep

  const auto again = run_cli({"sweep", sweep.string(), "--out", resumed.string(), "--jobs", "2", "--no-plots"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  std::string note = std::to_string(kept);
  note.insert(0, 1, '(');  // not "(" + s: GCC 12's false -Wrestrict
  note += " resumed)";
  EXPECT_NE(again.output.find(note), std::string::npos) << again.output;
  EXPECT_EQ(read_text(whole / "runs.csv"), read_text(resumed / "runs.csv"));
  EXPECT_EQ(read_text(whole / "aggregate.csv"), read_text(resumed / "aggregate.csv"));
}

TEST(SweepCommand, KeepRunsKeepsEachRunsOwnOutputs) {
  const auto dir = scratch_dir();
  const auto file = dir / "one.yaml";
  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                      << "set: {duration: 1, swarm.count: 4}\n";
  const auto out = dir / "out";
  const auto r = run_cli({"sweep", file.string(), "--out", out.string(), "--keep-runs", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto runs = read_csv(out / "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  const auto kept = out / "runs" / runs.rows[0][runs.column("run_id")];
  EXPECT_TRUE(std::filesystem::exists(kept / "trajectory.csv"));
  EXPECT_EQ(test::read_json(kept / "summary.json")["steps"], 40);
  EXPECT_FALSE(std::filesystem::exists(out / "plots"));  // no grid, no figures
}

TEST(SweepCommand, BadInputIsRefusedBeforeAnyRun) {
  const auto dir = scratch_dir();
  const auto file = dir / "bad.yaml";
  const auto out = dir / "out";
  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                      << "grid:\n  swarm.count: [4, six]\n";
  auto r = run_cli({"sweep", file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":3:20: grid.swarm.count.1: rejected by "), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));

  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\nseeds: 2\nseedz: 1\n";
  r = run_cli({"sweep", file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(file.string() + ":3:1: seedz: unknown key 'seedz' (did you mean 'seeds'?)"), std::string::npos)
      << r.output;

  // A non-empty directory that is not a sweep's is not touched.
  std::filesystem::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\nset: {duration: 1}\n";
  r = run_cli({"sweep", file.string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("holds no sweep"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "runs"));
}

TEST(SweepCommand, FigureDataRunsInAscendingOrderOfANumericGridKey) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const auto dir = scratch_dir();
  const auto file = dir / "sweep.yaml";
  std::ofstream(file) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                      << "controllers: [olfati_saber]\ngrid:\n  swarm.count: [6, 3, 4]\nset: {duration: 0.5}\n";
  const auto out = dir / "out";
  const auto r = run_cli({"sweep", file.string(), "--out", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream data(out / "plots" / "dynamic_threat__swarm.count.dat");
  std::vector<double> xs;
  for (std::string line; std::getline(data, line);)
    if (!line.empty() && line[0] != '#') xs.push_back(std::stod(line.substr(0, line.find(' '))));
  EXPECT_EQ(xs, (std::vector<double>{3, 4, 6}));
}

}  // namespace
}  // namespace starling
