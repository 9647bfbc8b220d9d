// A full disk: a run or sweep whose output file system fills up fails with a
// message naming the file and "No space left on device" and a non-zero exit
// code, and leaves no file that claims to be complete. The disk is a small
// tmpfs mounted for the test (CI runs as root); where mounting is not
// permitted the test is skipped with the reason.

#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::run_cli;
using test::scratch_dir;
using test::source_path;
namespace fs = std::filesystem;

/// A tmpfs of `bytes` at `dir`, unmounted when the test ends.
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, std::size_t bytes) : dir_(dir) {
    fs::create_directories(dir_);
    const std::string options = "size=" + std::to_string(bytes);
    if (mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0) mounted_ = true;
    else why_ = std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  const std::string& why() const { return why_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string why_;
};

#define MOUNT_OR_SKIP(disk)                                                          \
  if (!(disk).mounted()) {                                                           \
    GTEST_SKIP() << "cannot mount a tmpfs to fill (needs root): " << (disk).why(); \
  }

/// No summary.json, and every data file still under its temporary name.
void expect_nothing_claims_completion(const fs::path& run) {
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv"})
    EXPECT_FALSE(fs::exists(run / f)) << f;
}

std::vector<std::string> run_args(const fs::path& out, const std::string& duration) {
  return {"run",   source_path("scenarios/dynamic_threat.yaml").string(), "--out", out.string(), "--quiet",
          "--set", "duration=" + duration, "--set", "record_every=1"};
}

TEST(FullDisk, ARunThatFillsTheDiskWhileRunningFailsCleanly) {
  // The trajectory outgrows the disk long before the end: a write during the run fails.
  const auto dir = scratch_dir();
  SmallDisk disk(dir / "disk", 256 * 1024);
  MOUNT_OR_SKIP(disk);
  const auto r = run_cli(run_args(dir / "disk" / "run", "20"));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("error: cannot write output: " + (dir / "disk" / "run").string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  expect_nothing_claims_completion(dir / "disk" / "run");
}

TEST(FullDisk, ARunThatFillsTheDiskAtTheEndFailsCleanly) {
  // Small enough to stay in the write buffer: the failure comes when the files are completed.
  const auto dir = scratch_dir();
  SmallDisk disk(dir / "disk", 64 * 1024);
  MOUNT_OR_SKIP(disk);
  const auto r = run_cli(run_args(dir / "disk" / "run", "2"));
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  expect_nothing_claims_completion(dir / "disk" / "run");
}

TEST(FullDisk, ASweepThatFillsTheDiskFailsCleanly) {
  const auto dir = scratch_dir();
  const auto sweep = dir / "sweep.yaml";
  std::ofstream(sweep) << "base: " << source_path("scenarios/dynamic_threat.yaml").string() << "\n"
                       << "seeds: 3\n"
                       << "set: {duration: 1, swarm.count: 4}\n";
  for (const bool keep_runs : {false, true}) {
    SCOPED_TRACE(keep_runs ? "--keep-runs" : "rows only");
    SmallDisk disk(dir / (keep_runs ? "disk2" : "disk1"), 8 * 1024);
    MOUNT_OR_SKIP(disk);
    const auto out = dir / (keep_runs ? "disk2" : "disk1") / "out";
    std::vector<std::string> args = {"sweep", sweep.string(), "--out", out.string(), "--quiet", "--no-plots"};
    if (keep_runs) args.push_back("--keep-runs");
    const auto r = run_cli(args);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    // Tables are written only when they can all be: none here, or ones that say runs were lost.
    EXPECT_FALSE(fs::exists(out / "aggregate.csv") && !fs::exists(out / "runs.csv"));
    if (fs::exists(out / "runs.csv")) {
      EXPECT_EQ(r.exit_code, 1) << r.output;
      EXPECT_NE(test::read_text(out / "runs.csv").find(",lost,"), std::string::npos);
    } else {
      EXPECT_EQ(r.exit_code, 4) << r.output;
      for (const char* f : {"aggregate.csv", "timing.csv", "sweep.yaml"}) EXPECT_FALSE(fs::exists(out / f)) << f;
    }
  }
}

}  // namespace
}  // namespace starling
