// SIGKILL, the signal nothing can catch: a sweep killed at random moments and
// restarted with the same command each time ends with the same runs.csv and
// aggregate.csv as an uninterrupted sweep; a killed run leaves no file that
// claims to be complete (no summary.json, every data file still `.partial`),
// even in a directory that held a complete run before (--force).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <random>
#include <thread>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

/// Starts the starling executable with `args` (output discarded); returns its pid.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    std::vector<char*> argv{const_cast<char*>(test::starling_exe())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(test::starling_exe(), argv.data());
    _exit(127);
  }
  return pid;
}

/// Waits `delay`, sends SIGKILL; true if the process died of it (false: it had already finished).
bool kill_after(pid_t pid, std::chrono::milliseconds delay) {
  std::this_thread::sleep_for(delay);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

/// The random moments, drawn afresh each time and printed so a failure can be replayed by hand.
std::mt19937 moments() {
  const unsigned seed = std::random_device{}();
  std::cout << "kill moments drawn with seed " << seed << "\n";
  return std::mt19937(seed);
}

TEST(Kill9, SweepKilledAtRandomMomentsAndResumedGivesTheSameTables) {
  const auto dir = scratch_dir();
  const auto sweep = dir / "sweep.yaml";
  std::ofstream(sweep) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                       << "controllers: [starling, olfati_saber]\n"
                       << "seeds: 8\n"  // 2 controllers x 2 counts x 8 seeds = 32 runs
                       << "grid:\n  swarm.count: [4, 6]\n"
                       << "set: {duration: 3}\n";
  const auto whole = dir / "whole", killed = dir / "killed";
  const auto start = Clock::now();
  const auto r = run_cli({"sweep", sweep.string(), "--out", whole.string(), "--jobs", "2", "--quiet", "--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto full_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();

  // Each attempt is killed at a random moment after it has stored at least one more row than the
  // attempt before (so every kill lands while runs are in flight, and the sweep progresses), within
  // about two runs' time of that row.
  // Six attempts advance the sweep by about three rows each, well short of its 32 runs,
  // however slow the machine (ASan, a loaded CI runner): the kills leave runs to resume.
  constexpr std::size_t kRuns = 32;
  const long per_run_ms = std::max<long>(1, full_ms / static_cast<long>(kRuns));
  std::mt19937 rng = moments();
  std::uniform_int_distribution<long> extra(0, 2 * per_run_ms);
  const std::vector<std::string> args = {"sweep", sweep.string(), "--out", killed.string(), "--jobs", "2",
                                         "--quiet", "--no-plots"};
  auto stored = [&] {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(killed / "runs", ec)) n += e.path().extension() == ".json";
    return n;
  };
  int kills = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    const std::size_t before = stored();
    const pid_t pid = spawn(args);
    const auto deadline = Clock::now() + std::chrono::seconds(60);
    while (stored() <= before && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const long ms = extra(rng);
    const bool died = kill_after(pid, std::chrono::milliseconds(ms));
    std::cout << "attempt " << attempt << ": " << before << " rows stored before, SIGKILL " << ms
              << " ms after the next" << (died ? "" : " (had finished)") << "\n";
    kills += died;
    // An unfinished sweep has no tables. (Once every run is stored the sweep is writing them, and
    // a kill then may leave the finished ones.)
    if (died && stored() < kRuns) {
      EXPECT_FALSE(fs::exists(killed / "aggregate.csv")) << attempt;
    }
  }
  EXPECT_GE(kills, 5);
  EXPECT_LT(stored(), kRuns) << "the kills left nothing to resume";

  const auto again = run_cli(args);
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(read_text(whole / "runs.csv"), read_text(killed / "runs.csv"));
  EXPECT_EQ(read_text(whole / "aggregate.csv"), read_text(killed / "aggregate.csv"));
}

/// Every file a killed run left: only `.NAME.partial`, and no summary.json.
void expect_nothing_claims_completion(const fs::path& run) {
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  for (const auto& e : fs::directory_iterator(run)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory()) continue;
    EXPECT_TRUE(name.front() == '.' && e.path().extension() == ".partial") << name;
  }
}

/// A run that cannot finish before the kill: 4 million steps (dynamic_threat simulates 300 s in
/// under a second on the CI machine, so "long" has to be far longer than any kill delay).
std::vector<std::string> long_run(const fs::path& out, bool force) {
  std::vector<std::string> a = {"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", out.string(),
                                "--quiet", "--threads", "1", "--set", "duration=100000"};
  if (force) a.push_back("--force");
  return a;
}

/// Waits (up to 30 s) until `file` exists.
void wait_for(const fs::path& file) {
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (!fs::exists(file) && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

TEST(Kill9, AKilledRunLeavesNoFileClaimingToBeComplete) {
  // Killed at a random moment after it has started writing (its partial trajectory exists).
  const auto dir = scratch_dir();
  std::mt19937 rng = moments();
  std::uniform_int_distribution<long> delay(0, 1000);
  for (int k = 0; k < 3; ++k) {
    const auto run = dir / ("run" + std::to_string(k));
    const long ms = delay(rng);
    const pid_t pid = spawn(long_run(run, false));
    wait_for(run / ".trajectory.csv.partial");
    ASSERT_TRUE(kill_after(pid, std::chrono::milliseconds(ms))) << "finished within " << ms << " ms";
    expect_nothing_claims_completion(run);
  }
}

TEST(Kill9, AKilledRunDoesNotInheritTheCompleteSummaryOfThePreviousRun) {
  const auto dir = scratch_dir();
  const auto run = dir / "run";
  const auto first = run_cli({"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", run.string(),
                              "--quiet", "--set", "duration=1"});
  ASSERT_EQ(first.exit_code, 0) << first.output;
  ASSERT_TRUE(fs::exists(run / "summary.json"));
  // Killed once its own partial trajectory exists, i.e. after it has started writing.
  const pid_t pid = spawn(long_run(run, true));
  wait_for(run / ".trajectory.csv.partial");
  ASSERT_TRUE(kill_after(pid, std::chrono::milliseconds(200)));
  // The earlier run's summary said "complete": true; it must be gone, or plot would trust it.
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  const auto plot = run_cli({"plot", run.string(), "--quiet"});
  EXPECT_EQ(plot.exit_code, 2) << plot.output;
  EXPECT_NE(plot.output.find("summary.json: cannot read"), std::string::npos) << plot.output;
}

}  // namespace
}  // namespace starling
