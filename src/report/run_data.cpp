#include "starling/report/run_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/report/csv_table.hpp"
#include "starling/report/run_summary.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::report {

namespace {

/// Index column -> int, checked against the number of entities.
int checked_id(double v, std::size_t limit, const std::filesystem::path& file, std::size_t row, const char* what) {
  // Range first: converting a huge double to an integer is undefined.
  if (!(v >= 0) || v >= static_cast<double>(limit) || v != std::floor(v)) {
    std::ostringstream msg;
    msg << file.string() << ":" << row + 2 << ": column \"id\": ";
    if (limit == 0) msg << "expected no rows (the scenario has no " << what << ")";
    else msg << "expected a " << what << " index 0 to " << limit - 1;
    msg << ", found " << v;
    throw InputError(msg.str());
  }
  return static_cast<int>(v);
}

}  // namespace

std::string RunData::controller_label() const {
  return profile.empty() ? controller : controller + " (" + profile + ")";
}

std::string RunData::title() const {
  return scenario.name + " \xe2\x80\x94 " + controller_label() + ", seed " + std::to_string(seed);
}

RunData load_run(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw InputError(dir.string() + ": not a directory (expected a run directory written by `starling run`)");
  RunData r;
  r.dir = dir;
  r.summary = read_run_summary(dir / "summary.json");
  r.controller = r.summary["controller"].get<std::string>();
  r.profile = r.summary["profile"].get<std::string>();
  r.seed = r.summary["seed"].get<std::uint64_t>();
  r.complete = r.summary["complete"].get<bool>();
  r.scenario = load_scenario((dir / "scenario.yaml").string());
  // The count sizes the tracks: it must be the scenario's, not any number a file claims.
  if (r.summary["uav_count"].get<std::uint64_t>() != static_cast<std::uint64_t>(r.scenario.swarm.count))
    throw InputError((dir / "summary.json").string() + ": field \"uav_count\": expected " +
                     std::to_string(r.scenario.swarm.count) + " (swarm.count of scenario.yaml), found " +
                     r.summary["uav_count"].dump());
  r.uav_count = r.scenario.swarm.count;

  {
    const auto file = dir / "trajectory.csv";
    const CsvTable t = read_csv_table(file, {"t", "id", "x", "y", "h", "psi", "V"});
    r.uavs.resize(static_cast<std::size_t>(r.uav_count));
    const auto &tt = t.num("t"), &id = t.num("id"), &x = t.num("x"), &y = t.num("y"), &h = t.num("h"),
               &psi = t.num("psi"), &V = t.num("V");
    for (std::size_t k = 0; k < t.rows(); ++k) {
      UavTrack& u = r.uavs[static_cast<std::size_t>(checked_id(id[k], r.uavs.size(), file, k, "UAV"))];
      u.t.push_back(tt[k]);
      u.x.push_back(x[k]);
      u.y.push_back(y[k]);
      u.h.push_back(h[k]);
      u.psi.push_back(psi[k]);
      u.V.push_back(V[k]);
    }
    if (t.rows() == 0) throw InputError(file.string() + ": no samples (expected at least the t = 0 rows)");
  }
  {
    const CsvTable t = read_csv_table(dir / "leader.csv", {"t", "x", "y", "h", "vx", "vy", "vh"});
    r.leader = {t.num("t"), t.num("x"), t.num("y"), t.num("h"), t.num("vx"), t.num("vy"), t.num("vh")};
  }
  {
    const auto file = dir / "obstacles.csv";
    const CsvTable t = read_csv_table(file, {"t", "id", "x", "y", "h", "min_clearance"});
    r.obstacles.resize(r.scenario.obstacles.size());
    const auto &tt = t.num("t"), &id = t.num("id"), &x = t.num("x"), &y = t.num("y"), &h = t.num("h"),
               &c = t.num("min_clearance");
    for (std::size_t k = 0; k < t.rows(); ++k) {
      ObstacleTrack& o =
          r.obstacles[static_cast<std::size_t>(checked_id(id[k], r.obstacles.size(), file, k, "obstacle"))];
      o.t.push_back(tt[k]);
      o.x.push_back(x[k]);
      o.y.push_back(y[k]);
      o.h.push_back(h[k]);
      o.min_clearance.push_back(c[k]);
    }
  }
  {
    const CsvTable t = read_csv_table(
        dir / "metrics.csv", {"t", "order", "safety", "tracking_error", "altitude_error", "min_obstacle_clearance",
                              "min_uav_distance", "virtual_zone_uavs", "evading", "following"});
    MetricSeries& m = r.metrics;
    m.t = t.num("t");
    m.order = t.num("order");
    m.safety = t.num("safety");
    m.tracking_error = t.num("tracking_error");
    m.altitude_error = t.num("altitude_error");
    m.min_obstacle_clearance = t.num("min_obstacle_clearance");
    m.min_uav_distance = t.num("min_uav_distance");
    m.virtual_zone_uavs = t.num("virtual_zone_uavs");
    m.evading = t.num("evading");
    m.following = t.num("following");
  }
  return r;
}

}  // namespace starling::report
