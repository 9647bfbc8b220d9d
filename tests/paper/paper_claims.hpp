#pragma once
// The paper's claims (docs/REPORTS.md, "Claims") over the runs of one
// scenario (five seeds each): starling in its default (calibrated) profile against the
// Olfati-Saber baseline, both with the same sensor, judged by the one judge
// of `starling compare` (report::judge_claims, docs/REPORTS.md). Each claim's
// sentence carries the numbers it rests on, so a failure message reads as a
// result.

#include <string>
#include <vector>

#include "paper/paper_runs.hpp"
#include "starling/report/claims.hpp"

namespace starling::paper {

/// Claims 1-4 for the runs of each controller, as `starling compare` judges them.
inline std::vector<report::Claim> judge(const std::vector<report::RunStats>& proposed,
                                        const std::vector<report::RunStats>& baseline, const Scenario& scenario) {
  return report::judge_claims(proposed, baseline, scenario.swarm.count, scenario.obstacles.size());
}

/// Claims 1-4 of one shipped scenario with one sensor, over kSeeds.
inline std::vector<report::Claim> verdicts(const std::string& scenario, const std::string& sensor) {
  const Comparison c = comparison(scenario, "calibrated", sensor);
  return judge(c.starling, c.baseline, test::shipped_scenario(scenario, {}));
}

}  // namespace starling::paper
