#pragma once
// Run-level statistics of the per-step metrics: min / mean / max of each
// series over every step (not only the recorded samples), and contact totals.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "starling/metrics/metrics.hpp"

namespace starling {

struct SeriesStats {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;             ///< of the finite values
  std::int64_t finite_count = 0;
  void add(double v);
  /// Mean of the finite values; +inf entries (e.g. no UAV pair in range) are left out.
  double mean() const { return finite_count ? sum / static_cast<double>(finite_count) : std::numeric_limits<double>::quiet_NaN(); }
};

class MetricsSummary {
 public:
  void add(const Metrics& m, std::span<const std::uint8_t> in_zone);
  const SeriesStats& series(const std::string& name) const;
  /// {"order": {"min", "mean", "max"}, ...} plus "contacts" and "final".
  nlohmann::ordered_json to_json() const;

 private:
  std::vector<std::pair<std::string, SeriesStats>> series_;
  std::int64_t obstacle_contact_steps_ = 0;  ///< steps with at least one UAV-zone contact
  std::int64_t obstacle_pair_total_ = 0;     ///< sum over steps of (UAV, zone) pairs in contact
  std::int64_t uav_pair_total_ = 0;          ///< sum over steps of UAV-UAV pairs in contact
  std::int64_t uav_contact_steps_ = 0;
  std::vector<std::uint8_t> ever_in_zone_;
  Metrics last_;
};

/// JSON number, or null for a non-finite value (JSON has no infinity).
nlohmann::ordered_json json_number(double v);

}  // namespace starling
