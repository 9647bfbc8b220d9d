#include "starling/report/claims.hpp"

#include <algorithm>
#include <cmath>

namespace starling::report {

namespace {

std::string f(double v, int decimals) { return format_fixed(v, decimals); }

std::string runs_phrase(std::size_t n) {
  return n == 1 ? "the run" : n == 2 ? "both runs" : "all " + std::to_string(n) + " runs";
}

std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  std::string s;
  for (std::size_t k = 0; k < seeds.size(); ++k) s += (k ? ", " : "") + std::to_string(seeds[k]);
  return (seeds.size() == 1 ? "seed " : "seeds ") + s;
}

Claim safety_claim(const std::vector<RunStats>& p) {
  Claim c{1, "safety", Verdict::held, ""};
  const std::string who = p.front().controller;
  std::vector<std::uint64_t> failed;
  for (const RunStats& r : p)
    if (r.value("safety.min") < 1.0 || r.value("contacts.obstacle_pair_contacts_total") > 0 ||
        r.value("contacts.uav_pair_contacts_total") > 0)
      failed.push_back(r.seed);
  const Spread clear = spread(p, "min_obstacle_clearance.min"), pair = spread(p, "min_uav_distance.min");
  const Spread safety = spread(p, "safety.min"), oc = spread(p, "contacts.obstacle_pair_contacts_total"),
               uc = spread(p, "contacts.uav_pair_contacts_total");
  std::string closest = clear.count ? "closest approach to an obstacle surface " + f(clear.min, 2) + " m, " : "";
  closest += pair.count ? "closest UAV pair " + f(pair.min, 2) + " m apart" : "no two UAVs ever within radio range";
  if (failed.empty()) {
    c.sentence =
        "Claim 1 (safety) held: in " + runs_phrase(p.size()) + " of " + who +
        " no UAV entered an obstacle zone (min safety 1, no obstacle contact) and no two UAV bodies touched; " +
        closest + ".";
  } else {
    c.verdict = Verdict::not_held;
    c.sentence = "Claim 1 (safety) did not hold: " + who + " had contacts in " + std::to_string(failed.size()) +
                 " of " + std::to_string(p.size()) + " runs (" + seed_list(failed) + "): min safety " +
                 f(safety.min, 3) + ", " + f(oc.mean * oc.count, 0) + " UAV-zone and " + f(uc.mean * uc.count, 0) +
                 " UAV-UAV contact pair-steps in total; " + closest + ".";
  }
  return c;
}

Claim baseline_worse_claim(const std::vector<RunStats>& p, const std::vector<RunStats>& b, int uav_count) {
  Claim c{2, "baseline worse", Verdict::not_held, ""};
  const std::string pn = p.front().controller, bn = b.front().controller;
  const Spread ps = spread(p, "safety.min"), bs = spread(b, "safety.min");
  const Spread pc = spread(p, "min_obstacle_clearance.min"), bc = spread(b, "min_obstacle_clearance.min");
  // Safety counts UAVs, so any lower mean is at least one UAV in one seed: measurable.
  const bool worse_safety = bs.mean < ps.mean - 0.5 / (uav_count * std::max<std::size_t>(1, b.size()));
  const bool worse_clear = bc.mean < pc.mean - kClearanceResolution;
  const std::string safety_text = "min safety " + f(bs.mean, 3) + " against " + f(ps.mean, 3) +
                                  (bs.mean < ps.mean ? " (" + f(ps.mean - bs.mean, 3) + " lower)" : "");
  const double dc = pc.mean - bc.mean;
  const std::string clear_text = "min obstacle clearance " + f(bc.mean, 2) + " m against " + f(pc.mean, 2) + " m (" +
                                 f(std::fabs(dc), 2) + " m " + (dc >= 0 ? "closer" : "farther") + ")";
  if (worse_safety || worse_clear) {
    c.verdict = Verdict::held;
    std::string what = worse_safety && worse_clear ? "on both safety and clearance"
                       : worse_safety              ? "on safety"
                                                   : "on minimum obstacle clearance";
    c.sentence = "Claim 2 (baseline worse) held: " + bn + " was measurably worse than " + pn + " " + what + ": " +
                 safety_text + ", " + clear_text + ", means over seeds.";
  } else {
    c.sentence = "Claim 2 (baseline worse) did not hold: " + bn + " was not measurably worse than " + pn +
                 " on safety or clearance: " + safety_text + ", " + clear_text + ", means over seeds.";
  }
  return c;
}

Claim order_claim(const std::vector<RunStats>& p, const std::vector<RunStats>& b) {
  Claim c{3, "order during avoidance", Verdict::not_judged, ""};
  const std::string pn = p.front().controller, bn = b.front().controller;
  const Spread pmin = spread(p, "avoidance.order_min"), bmin = spread(b, "avoidance.order_min");
  const Spread pmean = spread(p, "avoidance.order_mean"), bmean = spread(b, "avoidance.order_mean");
  if (pmin.count == 0 || bmin.count == 0) {
    c.sentence = "Claim 3 (order during avoidance) was not judged: no UAV of " +
                 std::string(pmin.count == 0 ? pn : bn) + " ever came within sensor range of an obstacle.";
    return c;
  }
  const bool by_min = pmin.mean > bmin.mean, by_mean = pmean.mean > bmean.mean;
  c.verdict = by_min && by_mean ? Verdict::held : by_min || by_mean ? Verdict::partly_held : Verdict::not_held;
  const std::string numbers = "the order parameter of " + pn + " dipped to " + f(pmin.mean, 3) + " (time-mean " +
                              f(pmean.mean, 3) + ") against " + f(bmin.mean, 3) + " (" + f(bmean.mean, 3) + ") for " +
                              bn + ", means over seeds of the avoidance window";
  if (c.verdict == Verdict::held)
    c.sentence = "Claim 3 (order during avoidance) held: " + numbers + ".";
  else if (c.verdict == Verdict::partly_held)
    c.sentence = "Claim 3 (order during avoidance) held only in part (" +
                 std::string(by_min ? "a smaller dip but a lower time-mean" : "a higher time-mean but a deeper dip") +
                 "): " + numbers + ".";
  else
    c.sentence = "Claim 3 (order during avoidance) did not hold: " + numbers + ".";
  return c;
}

Claim tracking_claim(const std::vector<RunStats>& p, const std::vector<RunStats>& b) {
  Claim c{4, "tracking", Verdict::held, ""};
  const Spread pe = spread(p, "final.tracking_error"), be = spread(b, "final.tracking_error");
  const std::string pn = p.front().controller, bn = b.front().controller;
  const bool p_ok = pe.count == static_cast<int>(p.size()) && pe.max <= kTrackingClaimMetres;
  const bool b_ok = be.count == static_cast<int>(b.size()) && be.max <= kTrackingClaimMetres;
  const std::string numbers =
      "final tracking error at most " + f(pe.max, 2) + " m for " + pn + " and " + f(be.max, 2) + " m for " + bn;
  if (p_ok && b_ok) {
    c.sentence = "Claim 4 (tracking) held: both swarms ended within " + f(kTrackingClaimMetres, 0) +
                 " m of the virtual leader in every run (" + numbers + ").";
  } else {
    c.verdict = p_ok || b_ok ? Verdict::partly_held : Verdict::not_held;
    const std::string who = !p_ok && !b_ok ? "neither swarm ended" : "the " + (p_ok ? bn : pn) + " swarm did not end";
    c.sentence = "Claim 4 (tracking) " +
                 std::string(c.verdict == Verdict::partly_held ? "held only in part" : "did not hold") + ": " + who +
                 " within " + f(kTrackingClaimMetres, 0) + " m of the virtual leader in every run (" + numbers +
                 ").";
  }
  return c;
}

}  // namespace

std::vector<Claim> judge_claims(const std::vector<RunStats>& proposed, const std::vector<RunStats>& baseline,
                                int uav_count, std::size_t obstacle_count) {
  std::vector<Claim> out;
  std::size_t incomplete = 0;
  for (const auto* runs : {&proposed, &baseline})
    for (const RunStats& r : *runs) incomplete += !r.complete;
  if (proposed.empty() || baseline.empty() || incomplete > 0) {
    const std::string why = proposed.empty() || baseline.empty()
                                ? "a controller has no runs"
                                : std::to_string(incomplete) + " of " +
                                      std::to_string(proposed.size() + baseline.size()) +
                                      " runs did not complete (see the run table)";
    const char* names[] = {"safety", "baseline worse", "order during avoidance", "tracking"};
    for (int k = 0; k < 4; ++k)
      out.push_back({k + 1, names[k], Verdict::not_judged,
                     "Claim " + std::to_string(k + 1) + " (" + names[k] + ") was not judged: " + why + "."});
    return out;
  }
  out.push_back(safety_claim(proposed));
  if (obstacle_count == 0) {
    out.push_back({2, "baseline worse", Verdict::not_judged,
                   "Claim 2 (baseline worse) was not judged: the scenario has no obstacles."});
  } else {
    out.push_back(baseline_worse_claim(proposed, baseline, uav_count));
  }
  out.push_back(order_claim(proposed, baseline));
  out.push_back(tracking_claim(proposed, baseline));
  return out;
}

std::vector<std::string> claim_rules() {
  return {
      "Claim 1 (safety): every run of the proposed controller has `safety.min` = 1 and no UAV-zone and no UAV-UAV "
      "contact (summary.json `contacts`).",
      "Claim 2 (baseline worse): the baseline's mean over seeds of `safety.min` is lower (by at least one UAV in one "
      "seed), or its mean `min_obstacle_clearance.min` is more than " +
          format_fixed(kClearanceResolution, 2) + " m smaller.",
      "Claim 3 (order during avoidance): over each run's avoidance window (first to last recorded sample with some "
      "UAV within sensor range of an obstacle surface) the proposed controller's minimum and time-mean order "
      "parameter, averaged over seeds, are both higher than the baseline's; one of the two is \"partly held\".",
      "Claim 4 (tracking): `final.tracking_error` is at most " + format_fixed(kTrackingClaimMetres, 0) +
          " m in every run of both controllers.",
  };
}

}  // namespace starling::report
