#include "starling/metrics/summary.hpp"

#include <algorithm>
#include <cmath>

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
    for (const char* name : {"order", "safety", "tracking_error", "altitude_error", "min_obstacle_clearance",
                             "min_uav_distance", "obstacle_contacts", "uav_contacts", "virtual_zone_uavs", "evading",
                             "following"})
      series_.emplace_back(name, SeriesStats{});
    ever_in_zone_.assign(in_zone.size(), 0);
  }
  const double values[] = {m.order, m.safety, m.tracking_error, m.altitude_error, m.min_obstacle_clearance,
                           m.min_uav_distance, double(m.obstacle_contacts), double(m.uav_contacts),
                           double(m.virtual_zone_uavs), double(m.evading), double(m.following)};
  for (std::size_t k = 0; k < series_.size(); ++k) series_[k].second.add(values[k]);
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
  j["contacts"] = {
      {"obstacle_contact_steps", obstacle_contact_steps_},
      {"obstacle_pair_contacts_total", obstacle_pair_total_},
      {"uavs_ever_in_obstacle_zone", std::count(ever_in_zone_.begin(), ever_in_zone_.end(), 1)},
      {"uav_contact_steps", uav_contact_steps_},
      {"uav_pair_contacts_total", uav_pair_total_},
  };
  j["final"] = {{"t", last_.t},
                {"order", last_.order},
                {"safety", last_.safety},
                {"tracking_error", last_.tracking_error},
                {"altitude_error", last_.altitude_error}};
  return j;
}

}  // namespace starling
