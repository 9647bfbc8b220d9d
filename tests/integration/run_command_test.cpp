// End-to-end runs of `starling run`: files, columns, constraints, determinism,
// refusals and interruption.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_csv;
using test::read_json;
using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

std::vector<std::string> split_header(const std::string& h) {
  std::vector<std::string> out;
  std::stringstream ss(h);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

TEST(RunCommand, WritesEveryDocumentedFileWithItsColumns) {
  const auto out = scratch_dir();
  const auto r = run_cli({"run", source_path("scenarios/static_and_dynamic.yaml").string(), "--out", out.string(),
                          "--force", "--quiet", "--set", "duration=2", "--set", "swarm.count=8"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json", "scenario.yaml",
                        "timing.json"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  // The headers are pinned here, not taken from the schema: format version 1 is stable.
  const auto traj = read_csv(out / "trajectory.csv");
  EXPECT_EQ(traj.header, split_header("t,id,x,y,h,psi,V,hdot,mode"));
  EXPECT_EQ(traj.rows.size(), 8u * (80 / 4 + 1));  // 80 steps, every 4th recorded, plus t = 0
  EXPECT_EQ(read_csv(out / "leader.csv").header, split_header("t,x,y,h,vx,vy,vh"));
  const auto obstacles = read_csv(out / "obstacles.csv");
  EXPECT_EQ(obstacles.header, split_header("t,id,shape,x,y,h,radius,min_clearance"));
  EXPECT_EQ(obstacles.rows.size(), 9u * 21u);
  EXPECT_EQ(read_csv(out / "metrics.csv").header,
            split_header("t,order,safety,tracking_error,altitude_error,min_obstacle_clearance,min_uav_distance,"
                         "obstacle_contacts,uav_contacts,virtual_zone_uavs,evading,following"));
  const auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["scenario"], "static_and_dynamic");
  EXPECT_EQ(summary["steps"], 80);
  EXPECT_EQ(summary["complete"], true);
  EXPECT_DOUBLE_EQ(summary["simulated_seconds"].get<double>(), 2.0);
  EXPECT_TRUE(summary["safety"].contains("min"));
  EXPECT_TRUE(summary["order"].contains("mean"));
  std::ifstream timing_file(out / "timing.json");
  const auto timing = nlohmann::ordered_json::parse(timing_file);
  // The phases' times, in step order, then statistics and record: each part of the run's wall time.
  std::vector<std::string> phases;
  double phase_sum = 0;
  for (const auto& [name, seconds] : timing.at("phase_seconds").items()) {
    phases.push_back(name);
    EXPECT_GE(seconds.get<double>(), 0.0) << name;
    phase_sum += seconds.get<double>();
  }
  EXPECT_EQ(phases, (std::vector<std::string>{"sense", "decide_and_integrate", "leader", "world_sync", "communicate",
                                               "evaluate", "statistics", "record"}));
  EXPECT_GT(phase_sum, 0.0);
  EXPECT_LE(phase_sum, timing.at("wall_seconds").get<double>());
  // No partial files remain after a complete run.
  for (const auto& e : std::filesystem::directory_iterator(out)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
}

TEST(RunCommand, EveryRecordedSampleSatisfiesTheVehicleConstraints) {
  const auto out = scratch_dir();
  const auto r = run_cli({"run", source_path("scenarios/static_and_dynamic.yaml").string(), "--out", out.string(),
                          "--quiet", "--set", "duration=20", "--set", "record_every=1"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto traj = read_csv(out / "trajectory.csv");
  const int V = traj.column("V"), hdot = traj.column("hdot"), psi = traj.column("psi"), id = traj.column("id");
  std::map<std::string, std::pair<double, double>> previous;  // id -> (V, psi) of the previous sample
  const double dt = 0.025;
  for (const auto& row : traj.rows) {
    const double v = std::stod(row[V]), c = std::stod(row[hdot]), p = std::stod(row[psi]);
    ASSERT_GE(v, 5.0);
    ASSERT_LE(v, 15.0);
    ASSERT_GE(c, -5.0);
    ASSERT_LE(c, 5.0);
    auto it = previous.find(row[id]);
    if (it != previous.end()) {
      const double turn = std::fabs(std::remainder(p - it->second.second, 2 * M_PI)) / dt;
      ASSERT_LE(turn, 50.0 / it->second.first + 1e-6) << "UAV " << row[id] << " at t = " << row[0];
    }
    previous[row[id]] = {v, p};
  }
}

TEST(RunCommand, SameSeedGivesByteIdenticalFilesWhateverTheThreadCount) {
  const auto a = scratch_dir("a"), b = scratch_dir("b"), c = scratch_dir("c");
  auto run = [&](const std::filesystem::path& out, const std::string& threads, const std::string& seed) {
    const auto r = run_cli({"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", out.string(),
                            "--threads", threads, "--seed", seed, "--quiet", "--force", "--set", "duration=6", "--set",
                            "swarm.count=20"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  };
  run(a, "1", "3");
  run(b, "2", "3");
  run(c, "1", "4");
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json", "scenario.yaml"})
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
  EXPECT_NE(read_text(a / "trajectory.csv"), read_text(c / "trajectory.csv"));
}

TEST(RunCommand, ResolvedScenarioReproducesTheRun) {
  const auto a = scratch_dir("a"), b = scratch_dir("b");
  auto r = run_cli({"run", source_path("scenarios/obstacle_dense.yaml").string(), "--out", a.string(), "--quiet",
                    "--set", "duration=3", "--set", "swarm.count=12", "--seed", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_cli({"run", (a / "scenario.yaml").string(), "--out", b.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trajectory.csv", "metrics.csv", "summary.json", "scenario.yaml"})
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
}

TEST(RunCommand, RefusesANonEmptyOutputDirectoryWithoutForce) {
  const auto out = scratch_dir();
  std::ofstream(out / "keep.txt") << "mine";
  const auto r = run_cli({"run", source_path("scenarios/obstacle_dense.yaml").string(), "--out", out.string(), "--quiet",
                          "--set", "duration=1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not empty; pass --force"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "trajectory.csv"));
}

TEST(RunCommand, BadScenarioExitsWithCode2AndWritesNothing) {
  const auto dir = scratch_dir();
  std::ofstream(dir / "bad.yaml") << "duration: 1\nleader: {start: [0, 0, 0], velocity: [1, 1, 1]}\nsensor: {range: 0}\n";
  const auto out = dir / "out";
  const auto r = run_cli({"run", (dir / "bad.yaml").string(), "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.yaml:3:17: sensor.range: expected a number > 0, got 0"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(RunCommand, OverrideErrorsNameTheOverrideNotTheScenarioFile) {
  const auto dir = scratch_dir();
  const std::string scenario = source_path("scenarios/obstacle_dense.yaml").string();
  auto r = run_cli({"run", scenario, "--out", (dir / "a").string(), "--set", "swarm.count=2000000"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --set swarm.count=2000000: expected an integer in [1, 100000]"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find(scenario + ":1:1"), std::string::npos) << r.output;
  r = run_cli({"run", scenario, "--out", (dir / "b").string(), "--controller", "olfati"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --controller olfati: controller.type: expected one of"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  EXPECT_FALSE(std::filesystem::exists(dir / "b"));
}

TEST(RunCommand, SigtermLeavesConsistentIncompleteOutputs) {
  const auto out = scratch_dir();
  std::filesystem::remove(out);
  const std::string scenario = source_path("scenarios/static_and_dynamic.yaml").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int devnull = open("/dev/null", O_WRONLY);
    dup2(devnull, 2);
    execl(test::starling_exe(), test::starling_exe(), "run", scenario.c_str(), "--out", out.c_str(), "--quiet", "--threads", "1",
          "--set", "duration=100000", static_cast<char*>(nullptr));  // far longer than the wait below
    _exit(127);
  }
  // Wait until the run is under way (its partial files exist), then stop it.
  for (int i = 0; i < 500 && !std::filesystem::exists(out / ".trajectory.csv.partial"); ++i) usleep(20000);
  usleep(300000);
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const auto summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["status"], "interrupted");
  const double reached = summary["simulated_seconds"].get<double>();
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 100000.0);
  // Every CSV parses: as many cells on every row as in the header, no sample after the time reached.
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv"}) {
    const auto csv = read_csv(out / f);
    ASSERT_FALSE(csv.rows.empty()) << f;
    for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.header.size()) << f;
    EXPECT_LE(std::stod(csv.rows.back()[0]), reached) << f;
  }
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST(RunCommand, NumericalFaultStopsTheRunAndKeepsTheRecords) {
  const auto dir = test::scratch_dir();
  // sqrt(1 - t) is NaN after t = 1 s.
  std::ofstream(dir / "nan.yaml") << "duration: 3\nswarm: {count: 4}\n"
                                     "leader: {start: [0, 0, 0], velocity: [\"sqrt(1-t)\", 1, 0]}\n";
  const auto out = dir / "out";
  const auto r = test::run_cli({"run", (dir / "nan.yaml").string(), "--out", out.string(), "--quiet"});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("non-finite"), std::string::npos) << r.output;
  const auto summary = test::read_json(out / "summary.json");
  EXPECT_EQ(summary["complete"], false);
  EXPECT_EQ(summary["status"], "fault");
  EXPECT_NEAR(summary["simulated_seconds"].get<double>(), 1.0, 0.05);
  const auto metrics = test::read_csv(out / "metrics.csv");
  for (const auto& row : metrics.rows)
    for (const auto& cell : row) ASSERT_EQ(cell.find("nan"), std::string::npos) << "NaN written into metrics.csv";
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST(RunCommand, MetricsAgreeWithTheRecordedTrajectories) {
  const auto out = test::scratch_dir();
  const auto r = test::run_cli({"run", test::source_path("scenarios/obstacle_dense.yaml").string(), "--out", out.string(),
                                "--quiet", "--set", "duration=1", "--set", "swarm.count=10"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto traj = test::read_csv(out / "trajectory.csv");
  const auto metrics = test::read_csv(out / "metrics.csv");
  const auto leader = test::read_csv(out / "leader.csv");
  // Recompute the t = 0 metrics from the first 10 trajectory rows.
  std::vector<Vec3> q;
  for (int i = 0; i < 10; ++i)
    q.emplace_back(std::stod(traj.rows[i][2]), std::stod(traj.rows[i][3]), std::stod(traj.rows[i][4]));
  double nearest = 1e9;
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < 10; ++i) {
    centroid += q[i] / 10.0;
    for (int j = i + 1; j < 10; ++j) nearest = std::min(nearest, (q[i] - q[j]).norm());
  }
  const Vec3 ql(std::stod(leader.rows[0][1]), std::stod(leader.rows[0][2]), std::stod(leader.rows[0][3]));
  EXPECT_NEAR(std::stod(metrics.rows[0][metrics.column("min_uav_distance")]), nearest, 1e-9);
  EXPECT_NEAR(std::stod(metrics.rows[0][metrics.column("tracking_error")]), (centroid - ql).norm(), 1e-9);
  EXPECT_NEAR(std::stod(metrics.rows[0][metrics.column("altitude_error")]), centroid.z() - ql.z(), 1e-9);
}

}  // namespace
}  // namespace starling
