#include "starling/metrics/summary.hpp"

#include <algorithm>
#include <cmath>

#include "starling/metrics/run_schema.hpp"

namespace starling {

void SeriesStats::add(double v) {
  min = std::min(min, v);
  max = std::max(max, v);
  if (std::isfinite(v)) {
    sum += v;
    ++finite_count;
  }
}

nlohmann::ordered_json json_number(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

void MetricsSummary::add(const Metrics& m, std::span<const std::uint8_t> in_zone) {
  if (series_.empty()) {
    for (const schema::MetricColumn& c : schema::kMetricSeries) series_.emplace_back(c.column.name, SeriesStats{});
    ever_in_zone_.assign(in_zone.size(), 0);
  }
  for (std::size_t k = 0; k < series_.size(); ++k) series_[k].second.add(schema::kMetricSeries[k].value(m));
  obstacle_contact_steps_ += m.obstacle_contacts > 0;
  uav_contact_steps_ += m.uav_contacts > 0;
  obstacle_pair_total_ += m.obstacle_contacts;
  uav_pair_total_ += m.uav_contacts;
  for (std::size_t i = 0; i < in_zone.size() && i < ever_in_zone_.size(); ++i) ever_in_zone_[i] |= in_zone[i];
  last_ = m;
}

const SeriesStats& MetricsSummary::series(const std::string& name) const {
  for (const auto& [n, s] : series_)
    if (n == name) return s;
  static const SeriesStats empty;
  return empty;
}

nlohmann::ordered_json MetricsSummary::to_json() const {
  nlohmann::ordered_json j;
  for (const auto& [name, s] : series_) {
    // Non-finite entries (a series that is +inf throughout, e.g. no obstacles) are written as null.
    j[name] = {{"min", json_number(s.min)}, {"mean", json_number(s.mean())}, {"max", json_number(s.max)}};
  }
  const std::int64_t contacts[] = {obstacle_contact_steps_, obstacle_pair_total_,
                                   std::count(ever_in_zone_.begin(), ever_in_zone_.end(), 1), uav_contact_steps_,
                                   uav_pair_total_};
  static_assert(std::size(contacts) == std::size(schema::kSummaryContacts));
  for (std::size_t k = 0; k < std::size(contacts); ++k)
    j["contacts"][std::string(schema::kSummaryContacts[k].name)] = contacts[k];
  j["final"]["t"] = last_.t;
  for (std::string_view name : schema::kSummaryFinal)
    j["final"][std::string(name)] = schema::find_metric(name)->value(last_);
  return j;
}

}  // namespace starling
