#include "starling/report/run_data.hpp"

#include "starling/common/errors.hpp"
#include "starling/report/run_dir.hpp"

namespace starling::report {

namespace {

void read_trajectory(const RunDir& dir, RunData& r) {
  RunCsv in(dir, "trajectory.csv", schema::kTrajectoryColumns);
  r.uavs.resize(static_cast<std::size_t>(r.uav_count));
  bool any = false;
  while (in.next()) {
    UavTrack& u = r.uavs[in.index_cell("id", r.uavs.size(), "UAV")];
    u.t.push_back(in.number("t"));
    u.x.push_back(in.number("x"));
    u.y.push_back(in.number("y"));
    u.h.push_back(in.number("h"));
    u.psi.push_back(in.number("psi"));
    u.V.push_back(in.number("V"));
    any = true;
  }
  if (!any) throw InputError(in.reader().file().string() + ": no samples (expected at least the t = 0 rows)");
}

void read_leader(const RunDir& dir, LeaderTrack& l) {
  RunCsv in(dir, "leader.csv", schema::kLeaderColumns);
  while (in.next()) {
    l.t.push_back(in.number("t"));
    l.x.push_back(in.number("x"));
    l.y.push_back(in.number("y"));
    l.h.push_back(in.number("h"));
    l.vx.push_back(in.number("vx"));
    l.vy.push_back(in.number("vy"));
    l.vh.push_back(in.number("vh"));
  }
}

void read_obstacles(const RunDir& dir, RunData& r) {
  RunCsv in(dir, "obstacles.csv", schema::kObstacleColumns);
  r.obstacles.resize(r.scenario.obstacles.size());
  while (in.next()) {
    ObstacleTrack& o = r.obstacles[in.index_cell("id", r.obstacles.size(), "obstacle")];
    o.t.push_back(in.number("t"));
    o.x.push_back(in.number("x"));
    o.y.push_back(in.number("y"));
    o.h.push_back(in.number("h"));
    o.min_clearance.push_back(in.number("min_clearance"));
  }
}

void read_metrics(const RunDir& dir, std::vector<Metrics>& out) {
  const std::vector<schema::Column> columns = schema::metrics_columns();
  RunCsv in(dir, "metrics.csv", columns);
  while (in.next()) {
    Metrics& m = out.emplace_back();
    m.t = in.number("t");
    for (const schema::MetricColumn& c : schema::kMetricSeries) {
      if (c.real)
        m.*c.real = in.number(c.column.name);
      else
        m.*c.count = in.count_cell(c.column.name);
    }
  }
}

}  // namespace

std::string RunData::controller_label() const {
  return profile.empty() ? controller : controller + " (" + profile + ")";
}

std::string RunData::title() const {
  return scenario.name + " \xe2\x80\x94 " + controller_label() + ", seed " + std::to_string(seed);
}

RunData load_run(const std::filesystem::path& path) {
  RunDir dir = open_run_dir(path);
  RunData r;
  r.dir = path;
  r.summary = std::move(dir.summary);
  r.controller = r.summary["controller"].get<std::string>();
  r.profile = r.summary["profile"].get<std::string>();
  r.seed = r.summary["seed"].get<std::uint64_t>();
  r.complete = r.summary["complete"].get<bool>();
  r.scenario = dir.scenario;
  r.uav_count = r.scenario.swarm.count;
  read_trajectory(dir, r);
  read_leader(dir, r.leader);
  read_obstacles(dir, r);
  read_metrics(dir, r.metrics);
  return r;
}

}  // namespace starling::report
