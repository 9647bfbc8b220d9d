#pragma once
// The run format's schema (docs/FORMATS.md): for each recorded file, its
// columns or fields with unit and meaning. The recorder, summary.json, the
// readers, the report's and the sweep's metric names all come from these
// tables; a test checks FORMATS.md's column lists against them. A column is
// added here (at the end of its table) and nowhere else.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "starling/metrics/metrics.hpp"

namespace starling::schema {

struct Column {
  std::string_view name;
  std::string_view unit;  ///< "" for dimensionless and for text
  std::string_view description;
};

/// A per-step metric: a metrics.csv column after `t`, and a summary.json
/// series with min, mean and max. Exactly one of the members is set.
struct MetricColumn {
  Column column;
  double Metrics::*real = nullptr;
  int Metrics::*count = nullptr;
  constexpr double value(const Metrics& m) const { return real ? m.*real : static_cast<double>(m.*count); }
};

inline constexpr Column kTime = {"t", "s", "simulated time"};

inline constexpr MetricColumn kMetricSeries[] = {
    {{"order", "", "order parameter Phi (eq. 26), in [-1/(n-1), 1]; 1 for a single UAV"}, &Metrics::order},
    {{"safety", "", "Phi_s = 1 - (UAVs whose body touches an obstacle's safety zone) / n (eq. 27, Bullet contacts)"},
     &Metrics::safety},
    {{"tracking_error", "m", "distance from the swarm centroid to the leader (eq. 28)"}, &Metrics::tracking_error},
    {{"altitude_error", "m", "mean altitude minus leader altitude, signed (eq. 29)"}, &Metrics::altitude_error},
    {{"min_obstacle_clearance", "m",
      "smallest UAV-centre-to-obstacle-surface distance, negative inside; `inf` without obstacles"},
     &Metrics::min_obstacle_clearance},
    {{"min_uav_distance", "m",
      "smallest distance between two UAV centres; `inf` if no two UAVs are within `radio.range`"},
     &Metrics::min_uav_distance},
    {{"obstacle_contacts", "", "(UAV, obstacle zone) pairs in contact (Bullet narrowphase)"}, nullptr,
     &Metrics::obstacle_contacts},
    {{"uav_contacts", "", "UAV-UAV body pairs in contact (centres closer than 2 `body_radius`)"}, nullptr,
     &Metrics::uav_contacts},
    {{"virtual_zone_uavs", "", "UAVs closer than `virtual_zone_clearance` to any obstacle surface"}, nullptr,
     &Metrics::virtual_zone_uavs},
    {{"evading", "", "UAVs in the evasion pattern"}, nullptr, &Metrics::evading},
    {{"following", "", "UAVs in the local-following pattern"}, nullptr, &Metrics::following},
};

/// summary.json "contacts": run totals of the contact series.
inline constexpr Column kSummaryContacts[] = {
    {"obstacle_contact_steps", "", "steps with at least one UAV touching an obstacle zone"},
    {"obstacle_pair_contacts_total", "", "sum over steps of (UAV, zone) pairs in contact"},
    {"uavs_ever_in_obstacle_zone", "", "distinct UAVs that touched a zone at some step"},
    {"uav_contact_steps", "", "steps with at least one UAV-UAV contact"},
    {"uav_pair_contacts_total", "", "sum over steps of UAV-UAV pairs in contact"},
};

/// summary.json "final": `t` and these metric series at the last step.
inline constexpr std::string_view kSummaryFinal[] = {"order", "safety", "tracking_error", "altitude_error"};

/// The statistics of each metric series in summary.json.
inline constexpr std::string_view kSeriesStatistics[] = {"min", "mean", "max"};

inline constexpr Column kTrajectoryColumns[] = {
    kTime,
    {"id", "", "UAV index, 0 to count - 1"},
    {"x", "m", "position"},
    {"y", "m", "position"},
    {"h", "m", "altitude"},
    {"psi", "rad", "heading, CCW from +x, wrapped to (-pi, pi]"},
    {"V", "m/s", "horizontal airspeed"},
    {"hdot", "m/s", "climb rate"},
    {"mode", "",
     "behaviour pattern in force: `collective`, `evasion` or `following` (the mode decided at the step that led to "
     "this state; `collective` at t = 0)"},
};

inline constexpr Column kLeaderColumns[] = {
    kTime,
    {"x", "m", "virtual leader position"},
    {"y", "m", "virtual leader position"},
    {"h", "m", "virtual leader altitude"},
    {"vx", "m/s", "virtual leader velocity"},
    {"vy", "m/s", "virtual leader velocity"},
    {"vh", "m/s", "virtual leader climb rate"},
};

inline constexpr Column kObstacleColumns[] = {
    kTime,
    {"id", "", "index in the scenario's `obstacles` list"},
    {"shape", "", "`cylinder`, `sphere` or `box`"},
    {"x", "m", "centre at time t"},
    {"y", "m", "centre at time t"},
    {"h", "m", "centre at time t (a cylinder's `h` is the middle of its z range)"},
    {"radius", "m", "cylinder or sphere radius; for a box, the radius of its circumscribed horizontal circle"},
    {"min_clearance", "m", "smallest distance from any UAV centre to this obstacle's surface (negative inside)"},
};

/// metrics.csv: `t`, then every metric series.
std::vector<Column> metrics_columns();

/// The names of `columns`, in order.
std::vector<std::string> names(std::span<const Column> columns);
/// The CSV header line (without line break): the names joined by commas.
std::string header(std::span<const Column> columns);

/// Position of the metric series called `name` in kMetricSeries, or its size.
/// (An index, not a pointer: GCC cannot compare pointers in a constant
/// expression under -fsanitize=undefined, and SummaryKey is consteval.)
constexpr std::size_t metric_index(std::string_view name) {
  std::size_t i = 0;
  while (i < std::size(kMetricSeries) && kMetricSeries[i].column.name != name) ++i;
  return i;
}

/// The metric series called `name`, or nullptr.
constexpr const MetricColumn* find_metric(std::string_view name) {
  const std::size_t i = metric_index(name);
  return i < std::size(kMetricSeries) ? &kMetricSeries[i] : nullptr;
}

/// The metric field of summary.json at dotted path `key` ("safety.min",
/// "contacts.uav_contact_steps", "final.tracking_error"), or an empty name.
constexpr Column summary_field(std::string_view key) {
  const std::size_t dot = key.find('.');
  if (dot == std::string_view::npos) return {};
  const std::string_view head = key.substr(0, dot), tail = key.substr(dot + 1);
  if (head == "contacts") {
    for (const Column& c : kSummaryContacts)
      if (c.name == tail) return c;
  } else if (head == "final") {
    if (tail == kTime.name) return kTime;
    for (std::string_view f : kSummaryFinal)
      if (f == tail) return kMetricSeries[metric_index(f)].column;
  } else if (const std::size_t m = metric_index(head); m < std::size(kMetricSeries)) {
    for (std::string_view s : kSeriesStatistics)
      if (s == tail) return kMetricSeries[m].column;
  }
  return {};
}

/// A summary.json metric path checked against the schema at compile time: a
/// misspelt or removed field is a build error, not a silent NaN.
struct SummaryKey {
  std::string_view path;
  consteval SummaryKey(const char* p) : path(p) {  // NOLINT(google-explicit-constructor): used as a literal
    if (summary_field(path).name.empty()) throw "not a metric field of summary.json (metrics/run_schema.hpp)";
  }
  std::string str() const { return std::string(path); }
};

}  // namespace starling::schema
