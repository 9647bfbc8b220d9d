// Reading sweep files: the accepted forms and the exact refusals
// (`file:line:col: key.path: ...`), and the run list built from them:
// canonical order, controller-specific keys, validation against the scenario.

#include <gtest/gtest.h>

#include "starling/common/errors.hpp"
#include "starling/sweep/run_list.hpp"
#include "starling/sweep/sweep_file.hpp"
#include "support/test_support.hpp"

namespace starling::sweep {
namespace {

const std::string kScenarios = test::source_path("scenarios").string();

SweepSpec parse(const std::string& text) { return parse_sweep_file(text, "s.yaml", kScenarios); }

std::string refusal(const std::string& text, bool build = false) {
  try {
    const SweepSpec spec = parse(text);
    if (build) build_run_list(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepFile, ReadsEveryKey) {
  const SweepSpec s = parse(
      "base: dynamic_threat.yaml\n"
      "controllers: [starling, olfati_saber]\n"
      "seeds: 3\n"
      "grid:\n"
      "  controller.alpha: [1.0, 2.5]\n"
      "  swarm.count: [4, 6]\n"
      "set: {duration: 2, leader.velocity: [6, 6, 4]}\n");
  ASSERT_EQ(s.bases.size(), 1u);
  EXPECT_EQ(s.bases[0].path, kScenarios + "/dynamic_threat.yaml");
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"starling", "olfati_saber"}));
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_EQ(s.grid.size(), 2u);
  EXPECT_EQ(s.grid[0].key, "controller.alpha");
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"1.0", "2.5"}));  // as written
  ASSERT_EQ(s.set.size(), 2u);
  EXPECT_EQ(s.set[1].value.path, "leader.velocity");
  EXPECT_EQ(s.set[1].value.value, "[6, 6, 4]");
  EXPECT_EQ(parse("base: dynamic_threat.yaml\nseeds: [7, 3]\n").seeds, (std::vector<std::uint64_t>{7, 3}));
  EXPECT_EQ(parse("base: dynamic_threat.yaml\n").seeds, (std::vector<std::uint64_t>{1}));
  EXPECT_TRUE(s.plots.empty());
  EXPECT_EQ(parse("base: dynamic_threat.yaml\nplots: [min_uav_distance.min, contacts.obstacle_contact_steps]\n").plots,
            (std::vector<std::string>{"min_uav_distance.min", "contacts.obstacle_contact_steps"}));
}

TEST(SweepFile, RefusalsNameFileLineColumnAndKey) {
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nseed: 3\n"),
            "s.yaml:2:1: seed: unknown key 'seed' (did you mean 'seeds'?)");
  EXPECT_EQ(refusal("seeds: 3\n"), "s.yaml:1:1: base: missing: the scenario file(s) to sweep");
  EXPECT_EQ(refusal("base: nope.yaml\n"),
            "s.yaml:1:7: base: '" + kScenarios + "/nope.yaml': no such scenario file (relative paths start at the "
            "sweep file's folder)");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ncontrollers: [starling, olfati_sabre]\n"),
            "s.yaml:2:25: controllers.1: unknown controller type 'olfati_sabre' (did you mean 'olfati_saber'?); expected one "
            "of starling, olfati_saber, leader_tracking, external");
  EXPECT_EQ(refusal("base: []\n"), "s.yaml:1:7: base: expected a scenario file path or a non-empty list of them");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ncontrollers: {a: 1}\n"),
            "s.yaml:2:14: controllers: expected a controller type or a non-empty list of them");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nseeds: 0\n"), "s.yaml:2:8: seeds: expected an integer >= 1, got '0'");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nseeds: [1, 1]\n"), "s.yaml:2:12: seeds.1: seed 1 is listed twice");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid: {swarm.count: []}\n"),
            "s.yaml:2:21: grid.swarm.count: expected a non-empty list of values");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid: {swarm.count: [4, 4]}\n"),
            "s.yaml:2:25: grid.swarm.count.1: value '4' is listed twice");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid: {leader.start: [[0, 0, 0]]}\n"),
            "s.yaml:2:23: grid.leader.start.0: expected a single value (number, true/false or a name); lists go in 'set'");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid: {seed: [1, 2]}\n"),
            "s.yaml:2:8: grid.seed: seeds are set by the top-level 'seeds' key");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid: {duration: [2]}\nset: {duration: 4}\n"),
            "s.yaml:3:7: set.duration: also a grid key; a key is either fixed or swept");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nplots: [safety.min, safety.median]\n"),
            "s.yaml:2:21: plots.1: expected a metric field of summary.json (docs/FORMATS.md), e.g. safety.min, "
            "min_uav_distance.min or contacts.obstacle_contact_steps; got 'safety.median'");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nplots: [order.mean, order.mean]\n"),
            "s.yaml:2:21: plots.1: 'order.mean' is listed twice");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nplots: []\n"),
            "s.yaml:2:8: plots: expected a list of 1 to 8 summary.json metric fields");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nseeds: 1000\ngrid: {swarm.count: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\n"
                    "controllers: [starling, olfati_saber]\nset: {duration: [1]}\n"
                    "x: 1\n").substr(0, 12),
            "s.yaml:6:1: ");
}

TEST(SweepFile, DuplicateKeysAreRefusedAtAnyDepthWithBothPositions) {
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nseeds: 2\nseeds: 3\n"),
            "s.yaml:3:1: seeds: duplicate key; first given at s.yaml:2:1");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ngrid:\n  swarm.count: [4]\n  swarm.count: [6]\n"),
            "s.yaml:4:3: grid.swarm.count: duplicate key; first given at s.yaml:3:3");
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\nset: {leader: {start: [0, 0, 0], start: [1, 1, 1]}}\n"),
            "s.yaml:2:34: set.leader.start: duplicate key; first given at s.yaml:2:16");
}

TEST(SweepFile, OverrideErrorsNameTheSweepEntryAndTheOverride) {
  // The sweep's `set` and `grid` values reach the scenario as overrides: the message names the
  // sweep-file entry, then the override, never a position in the base scenario.
  const std::string bad = refusal("base: dynamic_threat.yaml\nset: {swarm.count: 2000000}\n", true);
  EXPECT_EQ(bad, "s.yaml:2:7: set.swarm.count: rejected by " + kScenarios +
                     "/dynamic_threat.yaml: --set swarm.count=2000000: expected an integer in [1, 100000], got 2000000");
}

TEST(SweepFile, ScenarioKeysAreValidatedBeforeAnyRun) {
  // A path that does not exist in the scenario.
  const std::string missing = refusal("base: dynamic_threat.yaml\ngrid: {swarm.cont: [4, 6]}\n", true);
  EXPECT_EQ(missing.rfind("s.yaml:2:21: grid.swarm.cont.0: rejected by " + kScenarios +
                              "/dynamic_threat.yaml with controller starling: ", 0), 0u) << missing;
  EXPECT_NE(missing.find("swarm.cont"), std::string::npos);
  // A value of the wrong type.
  const std::string wrong = refusal("base: dynamic_threat.yaml\ngrid: {swarm.count: [4, many]}\n", true);
  EXPECT_EQ(wrong.rfind("s.yaml:2:25: grid.swarm.count.1: rejected by ", 0), 0u) << wrong;
  // A fixed value out of range.
  const std::string bad_set = refusal("base: dynamic_threat.yaml\nset: {dt: -1}\n", true);
  EXPECT_EQ(bad_set.rfind("s.yaml:2:7: set.dt: rejected by ", 0), 0u) << bad_set;
  // A controller key no listed controller has.
  EXPECT_EQ(refusal("base: dynamic_threat.yaml\ncontrollers: [olfati_saber]\ngrid: {controller.alpah: [1]}\n", true)
                .rfind("s.yaml:3:8: grid.controller.alpah: no controller of this sweep has the key 'controller.alpah'", 0),
            0u);
}

TEST(RunList, CanonicalOrderAndControllerSpecificKeys) {
  const SweepSpec s = parse(
      "base: dynamic_threat.yaml\n"
      "controllers: [starling, olfati_saber]\n"
      "seeds: [5, 2]\n"
      "grid:\n"
      "  controller.alpha: [1.0, 2.5]\n"
      "  swarm.count: [4, 6]\n"
      "set: {duration: 2}\n");
  const RunList list = build_run_list(s);
  // starling: 2 alpha x 2 counts x 2 seeds; olfati_saber has no alpha: 2 counts x 2 seeds.
  ASSERT_EQ(list.runs.size(), 12u);
  EXPECT_EQ(list.points, 6u);
  auto row = [&](std::size_t i) {
    const RunSpec& r = list.runs[i];
    return r.controller + " " + r.grid[0].value_or("-") + " " + r.grid[1].value_or("-") + " " + std::to_string(r.seed);
  };
  EXPECT_EQ(row(0), "starling 1.0 4 5");
  EXPECT_EQ(row(1), "starling 1.0 4 2");
  EXPECT_EQ(row(2), "starling 1.0 6 5");
  EXPECT_EQ(row(4), "starling 2.5 4 5");
  EXPECT_EQ(row(8), "olfati_saber - 4 5");
  EXPECT_EQ(row(11), "olfati_saber - 6 2");
  for (std::size_t i = 0; i < list.runs.size(); ++i) {
    EXPECT_EQ(list.runs[i].index, i);
    EXPECT_EQ(list.runs[i].point, i / 2);
    EXPECT_EQ(list.runs[i].scenario, "dynamic_threat");
  }
  // Ids are distinct and independent of the rest of the sweep (here: another seed list).
  std::set<std::string> ids;
  for (const auto& r : list.runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), list.runs.size());
  SweepSpec more = s;
  more.seeds = {5, 2, 9};
  const RunList bigger = build_run_list(more);
  EXPECT_EQ(bigger.runs[0].id, list.runs[0].id);
  EXPECT_EQ(bigger.runs[0].fingerprint, list.runs[0].fingerprint);
  // The scenario of a run carries every override.
  const Scenario sc = load_run_scenario(s, list.runs[6]);
  EXPECT_EQ(sc.swarm.count, 6);
  EXPECT_EQ(sc.seed, 5u);
  EXPECT_DOUBLE_EQ(sc.duration, 2.0);
}

TEST(RunList, FingerprintFollowsTheResolvedScenario) {
  const RunList a = build_run_list(parse("base: dynamic_threat.yaml\nset: {duration: 2}\n"));
  const RunList b = build_run_list(parse("base: dynamic_threat.yaml\nset: {duration: 3}\n"));
  EXPECT_EQ(a.runs[0].id, b.runs[0].id);                    // the same run of the sweep ...
  EXPECT_NE(a.runs[0].fingerprint, b.runs[0].fingerprint);  // ... but another scenario: not reused
  EXPECT_EQ(a.runs[0].controller, "starling");              // the base's own controller
}

}  // namespace
}  // namespace starling::sweep
