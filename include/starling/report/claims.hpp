#pragma once
// The paper's claims 1-4 (docs/REPORTS.md, "How the claims are judged"),
// judged from the numbers of one comparison: each verdict and its one-sentence explanation are computed from
// the runs' statistics, never written in advance.

#include <string>
#include <vector>

#include "starling/report/run_stats.hpp"

namespace starling::report {

/// Claim 2: a baseline clearance this much smaller (m) counts as measurably worse.
inline constexpr double kClearanceResolution = 0.05;
/// Claim 4: both swarms must end this close to the virtual leader (m).
inline constexpr double kTrackingClaimMetres = 15.0;

enum class Verdict { held, partly_held, not_held, not_judged };

struct Claim {
  int number = 0;    ///< 1-4 as in docs/REPORTS.md
  std::string name;  ///< "safety", "baseline worse", ...
  Verdict verdict = Verdict::not_judged;
  std::string sentence;  ///< one sentence, with the numbers it rests on
};

/// Judges claims 1-4 for `proposed` against `baseline` (the runs of each
/// controller over the same seeds). `uav_count` and `obstacle_count` come from
/// the scenario. Runs that did not complete make every claim not judged.
std::vector<Claim> judge_claims(const std::vector<RunStats>& proposed, const std::vector<RunStats>& baseline,
                                int uav_count, std::size_t obstacle_count);

/// How each claim is judged, one sentence per claim, for the report.
std::vector<std::string> claim_rules();

}  // namespace starling::report
