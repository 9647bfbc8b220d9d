// RunSession: the run driver stepped by its owner (as the Python package does)
// gives the run of run_scenario(), refuses to record a run already under way,
// and goes back to a checkpoint with its statistics.

#include "starling/record/run_scenario.hpp"

#include <gtest/gtest.h>

#include "starling/common/errors.hpp"
#include "starling/record/session_checkpoint.hpp"
#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

Scenario short_run() { return test::shipped_scenario("dynamic_threat", {"swarm.count=8", "duration=1"}); }

TEST(RunSession, SteppedByHandGivesTheSummaryAndFilesOfRunScenario) {
  const Scenario s = short_run();
  const auto a = test::scratch_dir("a"), b = test::scratch_dir("b");
  RunOptions options;
  options.out_dir = a;
  options.quiet = true;
  const RunResult whole = run_scenario(s, options);

  RunSession run(s, 2);
  run.record_to(b, true);
  int observed = 0;
  run.on_step([&](const Simulation&) { ++observed; });
  while (!run.done()) run.step();
  const RunResult by_hand = run.finish(RunStatus::complete, "", 1);
  EXPECT_EQ(observed, 41);  // now, then after each of the 40 steps
  EXPECT_EQ(by_hand.summary, whole.summary);
  for (const char* f : {"trajectory.csv", "leader.csv", "obstacles.csv", "metrics.csv", "summary.json", "scenario.yaml"})
    EXPECT_EQ(test::read_text(a / f), test::read_text(b / f)) << f;
  EXPECT_TRUE(run.finished());
  EXPECT_THROW(run.finish(RunStatus::complete, "", 1), std::logic_error);
}

TEST(RunSession, RecordsOnlyFromTheFirstStep) {
  RunSession run(short_run(), 1);
  run.step();
  EXPECT_THROW(run.record_to(test::scratch_dir("late"), true), InputError);
  EXPECT_FALSE(run.recording());
}

TEST(RunSession, RunToEndContinuesFromWhereTheOwnerStopped) {
  const Scenario s = short_run();
  RunOptions quiet;
  quiet.quiet = true;
  const RunResult whole = run_scenario(s, quiet);
  RunSession run(s, 1);
  for (int k = 0; k < 13; ++k) run.step();
  const RunResult rest = run_to_end(run, quiet);
  EXPECT_EQ(rest.status, RunStatus::complete);
  EXPECT_EQ(rest.steps, 40);
  EXPECT_EQ(rest.summary, whole.summary);
}

TEST(RunSession, SteppingOnFromARestoredCheckpointGivesTheUnbrokenRun) {
  // Realistic conditions: radio buffers, tracks, gusts and GNSS errors are in the state too.
  const Scenario s = test::shipped_scenario("dynamic_threat", {"swarm.count=8", "duration=1", "conditions=realistic"});
  RunOptions quiet;
  quiet.quiet = true;
  RunSession straight(s, 1);
  const RunResult whole = run_to_end(straight, quiet);

  RunSession run(s, 2);
  for (int k = 0; k < 17; ++k) run.step();
  const SessionCheckpoint at17 = run.checkpoint();
  const std::uint64_t hash17 = run.simulation().state_hash();
  for (int k = 0; k < 11; ++k) run.step();  // a branch that is then abandoned
  EXPECT_NE(run.simulation().state_hash(), hash17);
  run.restore(at17);
  EXPECT_EQ(run.simulation().step_index(), 17);
  EXPECT_EQ(run.simulation().state_hash(), hash17);
  const RunResult resumed = run_to_end(run, quiet);
  EXPECT_EQ(resumed.summary, whole.summary);  // the abandoned steps left nothing in the statistics
}

TEST(RunSession, RefusesToRestoreWhileRecordingAfterFinishingOrAnotherScenario) {
  const Scenario s = short_run();
  RunSession recorded(s, 1);
  const SessionCheckpoint start = recorded.checkpoint();
  recorded.record_to(test::scratch_dir("restore"), true);
  recorded.step();
  EXPECT_THROW(recorded.restore(start), InputError);

  RunSession other(test::shipped_scenario("dynamic_threat", {"swarm.count=9", "duration=1"}), 1);
  EXPECT_THROW(other.restore(start), InputError);

  RunSession finished(s, 1);
  finished.finish(RunStatus::complete, "", 1);
  EXPECT_THROW(finished.restore(start), InputError);
}

}  // namespace
}  // namespace starling
