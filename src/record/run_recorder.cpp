#include "starling/record/run_recorder.hpp"

#include <charconv>

#include "starling/common/errors.hpp"
#include "starling/common/number_format.hpp"
#include "starling/metrics/run_schema.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling {

namespace {

void field(std::string& line, double v) {
  line += ',';
  append_double(line, v);  // +inf prints as "inf"
}

void append_index(std::string& line, std::size_t i) {
  char buf[24];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, i);
  line.append(buf, end);
}

}  // namespace

ObstacleRow obstacle_row(const Simulation& sim, std::size_t k) {
  const ObstacleSpec& o = sim.scenario().obstacles[k];
  // Boxes and meshes have no radius; the circle about the centre that holds
  // their footprint is written (the mesh itself is in the copied scenario).
  double radius = o.radius;
  if (o.shape == ShapeType::box) radius = 0.5 * std::hypot(o.size.x(), o.size.y());
  if (o.shape == ShapeType::mesh) radius = std::hypot(o.half_extents().x(), o.half_extents().y());
  return {o.center_at(sim.time()), radius, sim.obstacle_clearances()[k]};
}

RunRecorder::RunRecorder(const std::filesystem::path& dir, const Scenario& scenario, bool record_series)
    : dir_(dir), scenario_(scenario) {
  // A summary left by an earlier run in this directory (--force) must not vouch for this one,
  // which may yet be killed or fail to write: it comes back only with this run's end.
  std::error_code ec;
  std::filesystem::remove(dir / "summary.json", ec);
  if (ec) throw OutputError((dir / "summary.json").string() + ": cannot remove the previous run's summary: " + ec.message());
  if (!record_series) return;
  trajectory_.emplace(dir / "trajectory.csv");
  leader_.emplace(dir / "leader.csv");
  obstacles_.emplace(dir / "obstacles.csv");
  metrics_.emplace(dir / "metrics.csv");
  trajectory_->write(schema::header(schema::kTrajectoryColumns) + "\n");
  leader_->write(schema::header(schema::kLeaderColumns) + "\n");
  obstacles_->write(schema::header(schema::kObstacleColumns) + "\n");
  metrics_->write(schema::header(schema::metrics_columns()) + "\n");
}

void RunRecorder::append_trajectory_rows(const Simulation& sim, std::string& out) {
  const auto uavs = sim.uavs();
  const auto modes = sim.modes();
  const auto flying = sim.flying();
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    if (!flying[i]) continue;  // a stopped UAV's rows end where it left the flight
    const UavState& u = uavs[i];
    append_double(out, sim.time());
    out += ',';
    append_index(out, i);
    field(out, u.position.x());
    field(out, u.position.y());
    field(out, u.position.z());
    field(out, wrap_angle(u.psi));
    field(out, u.V);
    field(out, u.hdot);
    out += ',';
    out += kModeNames[static_cast<std::size_t>(modes[i])];
    out += '\n';
  }
}

void RunRecorder::record(const Simulation& sim) {
  if (!trajectory_) return;
  const double t = sim.time();
  line_.clear();
  append_trajectory_rows(sim, line_);
  trajectory_->write(line_);

  line_.clear();
  append_double(line_, t);
  const LeaderReference& l = sim.leader();
  for (int k = 0; k < 3; ++k) field(line_, l.q[k]);
  for (int k = 0; k < 3; ++k) field(line_, l.p[k]);
  line_ += '\n';
  leader_->write(line_);

  line_.clear();
  for (std::size_t k = 0; k < scenario_.obstacles.size(); ++k) {
    const ObstacleRow row = obstacle_row(sim, k);
    append_double(line_, t);
    line_ += ',';
    append_index(line_, k);
    line_ += ',';
    line_ += kShapeNames[static_cast<std::size_t>(scenario_.obstacles[k].shape)];
    for (int d = 0; d < 3; ++d) field(line_, row.center[d]);
    field(line_, row.radius);
    field(line_, row.min_clearance);
    line_ += '\n';
  }
  obstacles_->write(line_);

  const Metrics& m = sim.metrics();
  line_.clear();
  append_double(line_, t);
  for (const schema::MetricColumn& c : schema::kMetricSeries) {
    if (c.real) field(line_, m.*c.real);
    else line_ += ',' + std::to_string(m.*c.count);
  }
  line_ += '\n';
  metrics_->write(line_);
}

void RunRecorder::finish(const nlohmann::ordered_json& summary, const nlohmann::ordered_json& timing) {
  for (auto* f : {&trajectory_, &leader_, &obstacles_, &metrics_})
    if (*f) (*f)->commit();
  write_file_atomically(dir_ / "scenario.yaml", scenario_to_yaml(scenario_));
  write_file_atomically(dir_ / "timing.json", timing.dump(2) + "\n");
  // summary.json last: its presence with "complete": true means the run finished.
  write_file_atomically(dir_ / "summary.json", summary.dump(2) + "\n");
}

}  // namespace starling
