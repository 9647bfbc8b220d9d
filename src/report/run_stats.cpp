#include "starling/report/run_stats.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>

#include "starling/metrics/run_schema.hpp"
#include "starling/metrics/summary.hpp"

namespace starling::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr std::array<MetricDef, 16> kMetrics = {{
    {"safety.min", "min safety Φ_s", 3, true},
    {"min_obstacle_clearance.min", "min obstacle clearance", 2, true},
    {"min_uav_distance.min", "min UAV distance", 2, true},
    {"order.mean", "mean order Φ", 3, true},
    {"order.min", "min order Φ", 3, true},
    {"avoidance.order_min", "min order Φ in avoidance window", 3, false},
    {"avoidance.order_mean", "mean order Φ in avoidance window", 3, false},
    {"tracking_error.mean", "mean tracking error e_q", 2, true},
    {"final.tracking_error", "final tracking error e_q", 2, true},
    {"final.altitude_error", "final altitude error e_h", 2, true},
    {"contacts.obstacle_pair_contacts_total", "obstacle contacts (UAV-zone pair-steps)", 0, true},
    {"contacts.uavs_ever_in_obstacle_zone", "UAVs ever in an obstacle zone", 0, true},
    {"contacts.uav_pair_contacts_total", "UAV-UAV contacts (pair-steps)", 0, true},
    {"virtual_zone_uavs.max", "max UAVs in a virtual zone", 0, true},
    {"evading.max", "max UAVs evading", 0, true},
    {"following.max", "max UAVs following", 0, true},
}};

// Every summary row names a metric field of the run-format schema: checked by
// RunSchema.ReportMetricsAreSchemaFields (a static_assert here cannot be
// evaluated by GCC under -fsanitize=undefined).

/// summary.json value at a dotted path; NaN if absent or null.
double summary_value(const nlohmann::json& j, std::string_view key) {
  const nlohmann::json* node = &j;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = key.find('.', start);
    const std::string part(key.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (!node->is_object() || !node->contains(part)) return kNaN;
    node = &(*node)[part];
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return node->is_number() ? node->get<double>() : kNaN;
}

}  // namespace

std::span<const MetricDef> metric_defs() { return kMetrics; }

std::string_view MetricDef::unit() const {
  // The window rows are of the order parameter, dimensionless like every non-summary row.
  return from_summary ? schema::summary_field(key).unit : std::string_view();
}

AvoidanceWindow avoidance_window(const std::vector<Metrics>& m, double sensor_range) {
  AvoidanceWindow w;
  std::size_t first = m.size(), last = 0;
  for (std::size_t k = 0; k < m.size(); ++k)
    if (m[k].min_obstacle_clearance <= sensor_range) first = std::min(first, k), last = k;
  if (first == m.size()) return w;
  w.found = true;
  w.t0 = m[first].t;
  w.t1 = m[last].t;
  w.order_min = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (std::size_t k = first; k <= last; ++k) {
    w.order_min = std::min(w.order_min, m[k].order);
    sum += m[k].order;
  }
  w.order_mean = sum / static_cast<double>(last - first + 1);
  return w;
}

double RunStats::value(std::string_view key) const {
  for (std::size_t k = 0; k < kMetrics.size(); ++k)
    if (kMetrics[k].key == key) return values[k];
  assert(false && "unknown metric key");
  return kNaN;
}

RunStats run_stats(const RunData& run) {
  RunStats s;
  s.controller = run.controller;
  s.seed = run.seed;
  s.complete = run.complete;
  s.status = run.summary.value("status", run.complete ? "complete" : "incomplete");
  s.window = avoidance_window(run.metrics, run.scenario.sensor.range);
  for (const MetricDef& m : kMetrics) {
    if (m.from_summary)
      s.values.push_back(summary_value(run.summary, m.key));
    else if (m.key == "avoidance.order_min")
      s.values.push_back(s.window.found ? s.window.order_min : kNaN);
    else
      s.values.push_back(s.window.found ? s.window.order_mean : kNaN);
  }
  return s;
}

nlohmann::ordered_json to_json(const RunStats& s) {
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < kMetrics.size(); ++k) metrics[std::string(kMetrics[k].key)] = json_number(s.values[k]);
  nlohmann::ordered_json window = {{"found", s.window.found}};
  if (s.window.found) window["t0"] = s.window.t0, window["t1"] = s.window.t1;
  return {{"controller", s.controller}, {"seed", s.seed},     {"complete", s.complete},
          {"status", s.status},         {"avoidance_window", window}, {"metrics", metrics}};
}

RunStats run_stats_from_json(const nlohmann::ordered_json& j) {
  RunStats s;
  s.controller = j.at("controller").get<std::string>();
  s.seed = j.at("seed").get<std::uint64_t>();
  s.complete = j.at("complete").get<bool>();
  s.status = j.at("status").get<std::string>();
  const auto& w = j.at("avoidance_window");
  s.window.found = w.at("found").get<bool>();
  for (const MetricDef& m : kMetrics) {
    const auto& v = j.at("metrics").at(std::string(m.key));
    s.values.push_back(v.is_null() ? kNaN : v.get<double>());
  }
  if (s.window.found) {
    s.window.t0 = w.at("t0").get<double>(), s.window.t1 = w.at("t1").get<double>();
    s.window.order_min = s.value("avoidance.order_min");
    s.window.order_mean = s.value("avoidance.order_mean");
  }
  return s;
}

Spread spread(const std::vector<RunStats>& runs, std::string_view key) {
  Spread s;
  double sum = 0;
  for (const RunStats& r : runs) {
    const double v = r.value(key);
    if (!std::isfinite(v)) continue;
    s.min = s.count ? std::min(s.min, v) : v;
    s.max = s.count ? std::max(s.max, v) : v;
    sum += v;
    ++s.count;
  }
  if (s.count == 0) s.min = s.max = kNaN;
  s.mean = s.count ? sum / s.count : kNaN;
  return s;
}

std::string format_fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  // "-0.000" reads as a sign that is not there.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace starling::report
