// Flight conditions end to end: each key alone changes a run, the realistic
// preset is thread-count independent and differs from ideal, the radio's loss
// fraction in a run falls in its binomial interval, and each fault kind is
// handled (the run completes and the summary says what happened).

#include <gtest/gtest.h>

#include <cmath>

#include "starling/record/run_scenario.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

using test::state_hash;
using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;


Scenario dense(const std::vector<std::string>& extra = {}) {
  std::vector<std::string> o = {"duration=10", "swarm.count=24"};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::shipped_scenario("obstacle_dense", o);
}

TEST(Conditions, EachKeyAloneChangesARun) {
  const std::uint64_t ideal = state_hash(dense(), 1);
  const std::vector<std::string> keys = {
      "gnss.position_noise=1", "gnss.common_noise=1", "gnss.velocity_noise=0.2", "radio.range=10", "radio.loss=0.2", "radio.delay=0.1",
      "radio.rate_hz=10", "wind.mean=[2, 0, 0]", "wind.turbulence=1",
      "faults=[{uav: 3, at: 2, kind: stop}]", "faults=[{uav: 3, at: 0, kind: radio}]",
      "faults=[{uav: 0, at: 0, kind: sensor}]", "conditions=realistic"};
  for (const std::string& key : keys) EXPECT_NE(state_hash(dense({key}), 1), ideal) << key;
  // The correlation times shape a process that must be on to matter.
  EXPECT_NE(state_hash(dense({"gnss.position_noise=1", "gnss.position_correlation_time=5"}), 1),
            state_hash(dense({"gnss.position_noise=1"}), 1));
  EXPECT_NE(state_hash(dense({"wind.turbulence=1", "wind.gust_time=0.5"}), 1), state_hash(dense({"wind.turbulence=1"}), 1));
  // The timeout matters once neighbours leave range: remembered, they are dead-reckoned.
  EXPECT_NE(state_hash(dense({"radio.range=6", "radio.timeout=2"}), 1), state_hash(dense({"radio.range=6"}), 1));
}

TEST(Conditions, ExplicitIdealValuesAreTheIdealRun) {
  // Writing every ideal value out keeps the ideal, no-copy radio and the exact truth.
  EXPECT_EQ(state_hash(dense({"conditions=ideal", "gnss.position_noise=0", "radio.loss=0", "radio.delay=0",
                              "radio.rate_hz=0", "radio.timeout=0", "wind.mean=[0, 0, 0]", "wind.turbulence=0"}),
                       1),
            state_hash(dense(), 1));
}

TEST(Conditions, RealisticDynamicThreatIsIndependentOfTheThreadCountAndDiffersFromIdeal) {
  const Scenario realistic = test::shipped_scenario("dynamic_threat", {"duration=6", "swarm.count=20", "conditions=realistic"});
  const Scenario ideal = test::shipped_scenario("dynamic_threat", {"duration=6", "swarm.count=20"});
  const std::uint64_t one = state_hash(realistic, 1);
  EXPECT_EQ(one, state_hash(realistic, 2));
  EXPECT_NE(one, state_hash(ideal, 1));
}

TEST(Conditions, RealisticRunOfTheCliIsByteIdenticalWithOneAndTwoThreads) {
  const auto a = scratch_dir("a"), b = scratch_dir("b"), c = scratch_dir("c");
  auto run = [&](const std::filesystem::path& out, const std::string& threads, bool realistic) {
    std::vector<std::string> args = {"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", out.string(),
                                     "--threads", threads, "--quiet", "--force", "--set", "duration=6"};
    if (realistic) args.insert(args.end(), {"--conditions", "realistic"});
    const auto r = run_cli(args);
    ASSERT_EQ(r.exit_code, 0) << r.output;
  };
  run(a, "1", true);
  run(b, "2", true);
  run(c, "1", false);
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json", "scenario.yaml"})
    EXPECT_EQ(read_text(a / f), read_text(b / f)) << f;
  EXPECT_NE(read_text(a / "trajectory.csv"), read_text(c / "trajectory.csv"));
  const auto summary = test::read_json(a / "summary.json");
  EXPECT_EQ(summary["conditions"], "realistic");
  EXPECT_GT(summary["radio"]["lost"].get<std::int64_t>(), 0);
  EXPECT_EQ(test::read_json(c / "summary.json")["radio"]["lost"].get<std::int64_t>(), 0);
}

TEST(Conditions, RadioLossInARunFallsInItsBinomialInterval) {
  const RunResult r = run_scenario(dense({"radio.loss=0.15"}), RunOptions{});
  ASSERT_EQ(r.status, RunStatus::complete) << r.message;
  const double n = r.summary["radio"]["in_range"].get<double>();
  const double lost = r.summary["radio"]["lost"].get<double>();
  ASSERT_GT(n, 10000);
  EXPECT_EQ(r.summary["radio"]["received"].get<double>() + lost, n);
  EXPECT_NEAR(lost / n, 0.15, 3.29 * std::sqrt(0.15 * 0.85 / n));  // 99.9 %
}

TEST(Conditions, GnssErrorOfTheFlockHasItsSd) {
  // 400 UAVs x 3 axes at one instant: the sd estimate is within ~3 % of 2 m.
  Scenario s = test::shipped_scenario("murmuration", {"duration=0.5", "swarm.count=400", "gnss.position_noise=2"});
  Simulation sim(s, 2);
  while (sim.step_index() < s.step_count()) sim.step();
  double s2 = 0;
  for (int i = 0; i < 400; ++i) s2 += (sim.believed_position(i) - sim.uavs()[static_cast<std::size_t>(i)].position).squaredNorm();
  EXPECT_NEAR(std::sqrt(s2 / 1200.0), 2.0, 0.15);
}

TEST(Conditions, AUavFlyingWithoutCommandsDriftsByTheMeanWind) {
  // leader_tracking with zero gains commands nothing: the UAV holds speed, heading and altitude.
  const std::string text = R"(
duration: 10
swarm: {count: 1, init: {speed: [12, 12], climb_rate: [0, 0], heading: [0.3, 0.3]}}
controller: {type: leader_tracking, c6: 0, c7: 0}
leader: {start: [0, 0, 5], velocity: [10, 0, 0]}
)";
  Scenario still = parse_scenario(text, "still.yaml");
  Scenario windy = parse_scenario(text, "windy.yaml", {{"wind.mean", "[3, -1, 0]"}});
  Simulation a(still, 1), b(windy, 1);
  while (a.step_index() < still.step_count()) a.step(), b.step();
  const Vec3 drift = b.uavs()[0].position - a.uavs()[0].position;
  EXPECT_NEAR(drift.x(), 30.0, 1e-6);
  EXPECT_NEAR(drift.y(), -10.0, 1e-6);
  EXPECT_NEAR(drift.z(), 0.0, 1e-6);
  EXPECT_EQ(b.wind(0), Vec3(3, -1, 0));
}

TEST(Conditions, EachFaultKindIsHandledAndCounted) {
  for (const char* kind : {"radio", "sensor", "stop"}) {
    const auto out = scratch_dir(kind);
    const auto r = run_cli({"run", source_path("scenarios/obstacle_dense.yaml").string(), "--out", out.string(), "--quiet",
                            "--set", "duration=6", "--set", "swarm.count=12", "--set",
                            std::string("faults=[{uav: 4, at: 2, kind: ") + kind + "}]"});
    ASSERT_EQ(r.exit_code, 0) << kind << ": " << r.output;
    const auto summary = test::read_json(out / "summary.json");
    EXPECT_TRUE(summary["complete"].get<bool>()) << kind;
    EXPECT_EQ(summary["faults"]["applied"], 1) << kind;
    EXPECT_EQ(summary["faults"][kind], 1) << kind;
    EXPECT_EQ(summary["uavs_lost"], std::string(kind) == "stop" ? 1 : 0) << kind;
    // trajectory.csv: a stopped UAV's rows end before its stop time; the others keep all theirs.
    const test::Csv traj = test::read_csv(out / "trajectory.csv");
    const int t_col = traj.column("t"), id_col = traj.column("id");
    double last4 = -1, last5 = -1;
    for (const auto& row : traj.rows) {
      const double t = std::stod(row[static_cast<std::size_t>(t_col)]);
      if (row[static_cast<std::size_t>(id_col)] == "4") last4 = std::max(last4, t);
      if (row[static_cast<std::size_t>(id_col)] == "5") last5 = std::max(last5, t);
    }
    EXPECT_DOUBLE_EQ(last5, 6.0) << kind;
    if (std::string(kind) == "stop") EXPECT_LT(last4, 2.0);
    else EXPECT_DOUBLE_EQ(last4, 6.0) << kind;
  }
}

TEST(Conditions, ARadioFaultSilencesTheUav) {
  Scenario s = dense({"faults=[{uav: 2, at: 0, kind: radio}]"});
  s.duration = 1.0;
  const RunResult r = run_scenario(s, RunOptions{});
  // 24 UAVs broadcast at each of the 41 steps, but UAV 2 never.
  EXPECT_EQ(r.summary["radio"]["broadcasts"].get<std::int64_t>(), 23 * 41);
}

TEST(Conditions, EveryUavStoppedStillCompletes) {
  Scenario s = dense({"swarm.count=3", "faults=[{uav: 0, at: 1, kind: stop}, {uav: 1, at: 1, kind: stop}, {uav: 2, at: 1.5, kind: stop}]"});
  s.duration = 3.0;
  const RunResult r = run_scenario(s, RunOptions{});
  EXPECT_EQ(r.status, RunStatus::complete) << r.message;
  EXPECT_EQ(r.summary["uavs_lost"], 3);
}

}  // namespace
}  // namespace starling
