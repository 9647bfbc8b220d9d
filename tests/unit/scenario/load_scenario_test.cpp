#include "starling/scenario/load_scenario.hpp"

#include "starling/common/errors.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace starling {
namespace {

const char* kMinimal = R"(
name: minimal
duration: 1.0
leader: {start: [0, 0, 0], velocity: [6, 6, 4]}
)";

std::string error_of(const std::string& text, const std::vector<Override>& o = {}) {
  try {
    parse_scenario(text, "bad.yaml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioLoader, ShippedScenariosParse) {
  for (const char* name : {"obstacle_dense", "dynamic_threat", "static_and_dynamic"}) {
    const Scenario s = test::shipped_scenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.swarm.count, 50);
    EXPECT_GT(s.step_count(), 1000);
    EXPECT_FALSE(s.obstacles.empty());
  }
}

TEST(ScenarioLoader, DefaultsFillAMinimalScenario) {
  const Scenario s = parse_scenario(kMinimal, "minimal.yaml");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_DOUBLE_EQ(s.dt, 0.025);
  EXPECT_EQ(s.record_every, 4);
  EXPECT_EQ(s.swarm.count, 50);
  EXPECT_DOUBLE_EQ(s.vehicle.v_min, 5.0);
  EXPECT_DOUBLE_EQ(s.sensor.range, 15.0);
  EXPECT_EQ(s.step_count(), 40);
  EXPECT_TRUE(s.obstacles.empty());
}

TEST(ScenarioLoader, ResolvedYamlReadsBackIdentically) {
  const Scenario a = test::shipped_scenario("static_and_dynamic");
  const std::string yaml = scenario_to_yaml(a);
  const Scenario b = parse_scenario(yaml, "resolved.yaml");
  EXPECT_EQ(scenario_to_yaml(b), yaml);
  EXPECT_EQ(b.leader.velocity[0].expression, "10*sin(t/16)");
  ASSERT_EQ(b.obstacles.size(), a.obstacles.size());
  EXPECT_EQ(b.obstacles[0].motion.to, a.obstacles[0].motion.to);
}

TEST(ScenarioLoader, ConditionsAreIdealByDefault) {
  const Scenario s = parse_scenario(kMinimal, "minimal.yaml");
  EXPECT_EQ(s.conditions, ConditionsPreset::ideal);
  EXPECT_FALSE(s.gnss.active());
  EXPECT_FALSE(s.wind.active());
  EXPECT_DOUBLE_EQ(s.radio.range, 15.0);
  EXPECT_DOUBLE_EQ(s.radio.loss, 0.0);
  EXPECT_DOUBLE_EQ(s.sensor.dropout, 0.0);
  EXPECT_TRUE(s.faults.empty());
}

TEST(ScenarioLoader, KeysInTheFileOverrideTheRealisticPreset) {
  const std::string text = std::string(kMinimal) +
                           "conditions: realistic\nsensor: {dropout: 0}\nradio: {loss: 0.2}\n"
                           "faults: [{uav: 3, at: 0.5, kind: sensor}]\n";
  const Scenario s = parse_scenario(text, "realistic.yaml");
  EXPECT_EQ(s.conditions, ConditionsPreset::realistic);
  EXPECT_DOUBLE_EQ(s.sensor.dropout, 0.0);      // the file's
  EXPECT_DOUBLE_EQ(s.radio.loss, 0.2);          // the file's
  EXPECT_DOUBLE_EQ(s.sensor.range_noise, 0.03); // the preset's
  EXPECT_DOUBLE_EQ(s.radio.rate_hz, 10.0);
  EXPECT_DOUBLE_EQ(s.gnss.common_noise, 1.5);
  EXPECT_EQ(s.wind.mean, Vec3(1.5, 1.5, 0.0));
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::sensor);
  // The resolved file reproduces every value, preset or not.
  const std::string yaml = scenario_to_yaml(s);
  EXPECT_EQ(scenario_to_yaml(parse_scenario(yaml, "resolved.yaml")), yaml);
}

TEST(ScenarioLoader, OverridesReplaceValuesAndListEntries) {
  const Scenario s = test::shipped_scenario("dynamic_threat", {"swarm.count=7", "obstacles.0.radius=4.5", "seed=9"});
  EXPECT_EQ(s.swarm.count, 7);
  EXPECT_DOUBLE_EQ(s.obstacles[0].radius, 4.5);
  EXPECT_EQ(s.seed, 9u);
}

TEST(ScenarioLoader, ErrorsNameFileLineColumnAndKey) {
  const std::string text = std::string(kMinimal) + "swarm:\n  count: -3\n";
  EXPECT_EQ(error_of(text), "bad.yaml:6:10: swarm.count: expected an integer in [1, 100000], got -3");
}

TEST(ScenarioLoader, UnknownKeysSuggestTheClosestOne) {
  const std::string text = std::string(kMinimal) + "vehicle: {v_mni: 3}\n";
  EXPECT_EQ(error_of(text), "bad.yaml:5:11: vehicle.v_mni: unknown key 'v_mni' (did you mean 'v_min'?)");
}

TEST(ScenarioLoader, CrossFieldChecks) {
  EXPECT_NE(error_of(std::string(kMinimal) + "vehicle: {v_min: 20}\n").find("expected v_min <= v_max"), std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "dt: 0.3\n").find("expected dt <= 0.15"), std::string::npos);
  EXPECT_NE(error_of("duration: 1.01\nleader: {start: [0,0,0], velocity: [1,1,1]}\n").find("expected a multiple of dt"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kMinimal) + "obstacles:\n  - {shape: sphere, center: [5, 5, 5], radius: 2}\n")
                .find("obstacle overlaps the swarm's initial box"),
            std::string::npos);
}

TEST(ScenarioLoader, LeaderExpressionsMustParseAndUseOnlyT) {
  const std::string bad = "duration: 1\nleader: {start: [0, 0, 0], velocity: [\"sin(x)\", 1, 1]}\n";
  EXPECT_NE(error_of(bad).find("bad.yaml:2:39: leader.velocity.0: expected a number or an expression of t"),
            std::string::npos)
      << error_of(bad);
  const std::string broken = "duration: 1\nleader: {start: [0, 0, 0], velocity: [\"3*(t\", 1, 1]}\n";
  EXPECT_NE(error_of(broken).find("leader.velocity.0"), std::string::npos);
}

TEST(ScenarioLoader, RefusesNonYamlEmptyBinaryAndDeepInput) {
  EXPECT_NE(error_of("").find("empty scenario"), std::string::npos);
  EXPECT_NE(error_of("name: [unclosed").find("not valid YAML"), std::string::npos);
  EXPECT_NE(error_of(std::string("a\0b", 3)).find("not a text file"), std::string::npos);
  EXPECT_NE(error_of(std::string(200, '[') + std::string(200, ']')).find("nesting deeper than"), std::string::npos);
  EXPECT_NE(error_of("just a string").find("expected a mapping"), std::string::npos);
}

TEST(ScenarioLoader, OverridePathsMustExist) {
  EXPECT_NE(error_of(kMinimal, {{"obstacles.3.radius", "2"}}).find("does not exist"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {{"leader.start.7", "2"}}).find("not a valid index"), std::string::npos);
  EXPECT_NE(error_of(kMinimal, {{"vehicle.v_maxx", "2"}}).find("did you mean 'v_max'"), std::string::npos);
  EXPECT_THROW(Override::parse("novalue"), InputError);
}

TEST(ScenarioLoader, DuplicateKeysAreRefusedAtAnyDepthWithBothPositions) {
  EXPECT_EQ(error_of(std::string(kMinimal) + "duration: 3\n"),
            "bad.yaml:5:1: duration: duplicate key; first given at bad.yaml:3:1");
  EXPECT_EQ(error_of(std::string(kMinimal) + "vehicle:\n  v_min: 9\n  v_max: 20\n  v_min: 10\n"),
            "bad.yaml:8:3: vehicle.v_min: duplicate key; first given at bad.yaml:6:3");
  EXPECT_EQ(error_of(std::string(kMinimal) + "obstacles:\n  - {shape: sphere, center: [50, 50, 5], radius: 2, radius: 3}\n"),
            "bad.yaml:6:53: obstacles.0.radius: duplicate key; first given at bad.yaml:6:42");
  // Duplicates are refused also when an override replaces one of them, and inside an override's value.
  EXPECT_EQ(error_of(std::string(kMinimal) + "seed: 2\nseed: 3\n", {{"seed", "4"}}),
            "bad.yaml:6:1: seed: duplicate key; first given at bad.yaml:5:1");
  EXPECT_EQ(error_of(kMinimal, {{"swarm", "{count: 4, count: 5}"}}),
            "--set swarm={count: 4, count: 5}: swarm.count: duplicate key");
  // The same key in two different mappings is fine.
  EXPECT_EQ(error_of(std::string(kMinimal) + "obstacles:\n  - {shape: sphere, center: [50, 50, 5], radius: 2}\n"
                                              "  - {shape: sphere, center: [80, 50, 5], radius: 2}\n"),
            "");
}

TEST(ScenarioLoader, OverrideErrorsNameTheOverrideNotTheFile) {
  EXPECT_EQ(error_of(kMinimal, {{"swarm.count", "2000000"}}),
            "--set swarm.count=2000000: expected an integer in [1, 100000], got 2000000");
  EXPECT_EQ(error_of(kMinimal, {{"leader.start", "[0, x, 0]"}}),
            "--set leader.start=[0, x, 0]: leader.start.1: expected a number, got 'x'");
  EXPECT_EQ(error_of(kMinimal, {{"vehicle", "{v_mni: 3}"}}),
            "--set vehicle={v_mni: 3}: vehicle.v_mni: unknown key 'v_mni' (did you mean 'v_min'?)");
  // Cross-field checks name the override too; the last override of a path is the one cited.
  EXPECT_EQ(error_of(kMinimal, {{"dt", "0.01"}, {"dt", "0.3"}}).rfind("--set dt=0.3: expected dt <= 0.15", 0), 0u)
      << error_of(kMinimal, {{"dt", "0.3"}});
  // A flag that sets a key names itself, then the key.
  EXPECT_EQ(error_of(kMinimal, {{"controller.type", "nope", "--controller nope"}})
                .rfind("--controller nope: controller.type: expected one of", 0),
            0u);
  // Errors in the file's own keys still point into the file.
  EXPECT_EQ(error_of(std::string(kMinimal) + "swarm:\n  count: -3\n", {{"dt", "0.02"}}),
            "bad.yaml:6:10: swarm.count: expected an integer in [1, 100000], got -3");
}

}  // namespace
}  // namespace starling
