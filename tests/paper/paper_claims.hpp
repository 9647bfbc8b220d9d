#pragma once
// The paper's claims of issue 3 as verdicts over the runs of one scenario
// (five seeds each): starling in its default (calibrated) profile against the
// Olfati-Saber baseline, both with the same sensor. Each verdict carries the
// measured numbers, so a failure message reads as a result.

#include <cstdio>
#include <string>
#include <vector>

#include "paper/paper_runs.hpp"

namespace starling::paper {

struct Verdict {
  bool holds = false;
  std::string numbers;
};

inline std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

/// 1. Safety: no UAV ever touches an obstacle zone and no two UAV bodies ever touch, in every seed.
inline Verdict claim_safety(const std::vector<RunStats>& st) {
  Verdict v{true, ""};
  for (std::size_t k = 0; k < st.size(); ++k) {
    const RunStats& r = st[k];
    const bool ok = r.complete && r.safety_min == 1.0 && r.obstacle_contact_steps == 0 && r.uav_pair_contacts == 0;
    v.holds = v.holds && ok;
    v.numbers += fmt("seed %.0f: safety.min %.2f, obstacle-contact steps %.0f, UAV pair contacts %.0f", kSeeds[k],
                     r.safety_min, double(r.obstacle_contact_steps), double(r.uav_pair_contacts)) +
                 fmt(" (%.0f after 1 s), min clearance %.2f m; ", double(r.uav_pair_contacts_after_1s),
                     r.min_obstacle_clearance);
  }
  return v;
}

/// 2. The baseline is measurably worse on safety (by >= 0.02, one UAV in 50)
/// or on minimum obstacle clearance (by >= 0.5 m), seed means compared.
inline Verdict claim_baseline_worse(const std::vector<RunStats>& st, const std::vector<RunStats>& os) {
  const double s_st = mean_of(st, [](const RunStats& r) { return r.safety_min; });
  const double s_os = mean_of(os, [](const RunStats& r) { return r.safety_min; });
  const double c_st = mean_of(st, [](const RunStats& r) { return r.min_obstacle_clearance; });
  const double c_os = mean_of(os, [](const RunStats& r) { return r.min_obstacle_clearance; });
  Verdict v;
  v.holds = s_os <= s_st - 0.02 || c_os <= c_st - 0.5;
  v.numbers = fmt("mean safety.min starling %.3f vs baseline %.3f; mean min clearance starling %.2f m vs baseline %.2f m",
                  s_st, s_os, c_st, c_os);
  return v;
}

/// 3. Order during avoidance (steps with a UAV within sensor range of an
/// obstacle surface): starling's minimum and time-mean exceed the baseline's.
inline Verdict claim_order(const std::vector<RunStats>& st, const std::vector<RunStats>& os) {
  const double min_st = mean_of(st, [](const RunStats& r) { return r.window_order_min; });
  const double min_os = mean_of(os, [](const RunStats& r) { return r.window_order_min; });
  const double mean_st = mean_of(st, [](const RunStats& r) { return r.window_order_mean; });
  const double mean_os = mean_of(os, [](const RunStats& r) { return r.window_order_mean; });
  Verdict v;
  v.holds = min_st > min_os && mean_st > mean_os;
  v.numbers = fmt("avoidance-window order: min starling %.4f vs baseline %.4f, mean starling %.4f vs baseline %.4f", min_st,
                  min_os, mean_st, mean_os);
  return v;
}

/// 4. Tracking: both swarms end within 15 m of the virtual leader, every seed.
inline Verdict claim_tracking(const std::vector<RunStats>& st, const std::vector<RunStats>& os) {
  Verdict v{true, "final tracking error (m) starling:"};
  for (const RunStats& r : st) {
    v.holds = v.holds && r.complete && r.final_tracking_error < 15.0;
    v.numbers += fmt(" %.2f", r.final_tracking_error);
  }
  v.numbers += "; baseline:";
  for (const RunStats& r : os) {
    v.holds = v.holds && r.complete && r.final_tracking_error < 15.0;
    v.numbers += fmt(" %.2f", r.final_tracking_error);
  }
  return v;
}

/// All four verdicts of one scenario with one sensor.
struct ScenarioVerdicts {
  Verdict safety, baseline_worse, order, tracking;
};

inline ScenarioVerdicts verdicts(const std::string& scenario, const std::string& sensor) {
  std::vector<RunSpec> specs;
  for (int seed : kSeeds) specs.push_back({scenario, "starling", "calibrated", sensor, seed});
  for (int seed : kSeeds) specs.push_back({scenario, "olfati_saber", "", sensor, seed});
  const std::vector<RunStats> all = run_all(specs);
  const std::vector<RunStats> st(all.begin(), all.begin() + 5), os(all.begin() + 5, all.end());
  return {claim_safety(st), claim_baseline_worse(st, os), claim_order(st, os), claim_tracking(st, os)};
}

}  // namespace starling::paper
