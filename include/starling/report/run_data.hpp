#pragma once
// A recorded run read back from its directory (docs/FORMATS.md): the resolved
// scenario, summary.json and the four CSV files, regrouped per UAV and per
// obstacle. Read-only input to the figures and the comparison report.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "starling/metrics/metrics.hpp"
#include "starling/scenario/scenario.hpp"

namespace starling::report {

/// One UAV's recorded samples, in time order.
struct UavTrack {
  std::vector<double> t;        ///< s
  std::vector<double> x, y, h;  ///< m
  std::vector<double> psi;      ///< rad, wrapped to (-pi, pi] as recorded
  std::vector<double> V;        ///< m/s, horizontal airspeed
};

/// The virtual leader's samples (leader.csv).
struct LeaderTrack {
  std::vector<double> t, x, y, h;  ///< s, m
  std::vector<double> vx, vy, vh;  ///< m/s
};

/// One obstacle's samples (obstacles.csv rows with this id).
struct ObstacleTrack {
  std::vector<double> t, x, y, h;     ///< s, centre in m
  std::vector<double> min_clearance;  ///< m, closest UAV centre to the surface (negative inside)
};

struct RunData {
  std::filesystem::path dir;
  Scenario scenario;       ///< from the run's scenario.yaml
  nlohmann::json summary;  ///< summary.json as written
  std::string controller;  ///< summary "controller"
  std::string profile;     ///< summary "profile", "" if none
  std::uint64_t seed = 0;
  int uav_count = 0;
  bool complete = false;
  std::vector<UavTrack> uavs;  ///< index = UAV id
  LeaderTrack leader;
  std::vector<ObstacleTrack> obstacles;  ///< index = obstacle id (scenario order)
  std::vector<Metrics> metrics;  ///< metrics.csv, one entry per recorded sample

  /// "scenario — controller (profile), seed N", for figure titles.
  std::string title() const;
  /// "controller" or "controller (profile)".
  std::string controller_label() const;
};

/// Reads a run directory written by `starling run` (or `starling compare`).
/// @throws InputError naming the file (and line, for CSV rows) and what was expected.
RunData load_run(const std::filesystem::path& dir);

}  // namespace starling::report
