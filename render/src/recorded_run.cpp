#include "starling/render/recorded_run.hpp"

#include <string>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/report/run_dir.hpp"
#include "starling/render/snapshot_from_simulation.hpp"

namespace starling::render {

namespace {

using report::RunCsv;

/// A run file read through the shared run-directory reader, with a one-row look-ahead.
struct CsvStream {
  RunCsv in;
  bool has_row;
  CsvStream(const report::RunDir& dir, const char* file, std::span<const schema::Column> columns)
      : in(dir, file, columns), has_row(in.next()) {}
  void advance() { has_row = in.next(); }
  std::string_view t_text() const { return in.text("t"); }
  /// Fails at the current row, or after the last line when the file has ended.
  [[noreturn]] void fail(const std::string& what) const { in.reader().fail(what); }
};

Mode parse_mode(const CsvStream& csv, std::string_view s) {
  for (std::size_t m = 0; m < kModeNames.size(); ++m)
    if (s == kModeNames[m]) return static_cast<Mode>(m);
  csv.fail("unknown mode '" + std::string(s) + "'");
}

}  // namespace

struct RecordedRun::Impl {
  report::RunDir dir;
  std::vector<schema::Column> metric_columns = schema::metrics_columns();
  CsvStream trajectory, leader, obstacles, metrics;

  explicit Impl(const std::filesystem::path& path)
      : dir(report::open_run_dir(path)),
        trajectory(dir, "trajectory.csv", schema::kTrajectoryColumns),
        leader(dir, "leader.csv", schema::kLeaderColumns),
        obstacles(dir, "obstacles.csv", schema::kObstacleColumns),
        metrics(dir, "metrics.csv", metric_columns) {
    if (!trajectory.has_row)
      throw InputError((path / "trajectory.csv").string() + ": no samples (expected at least the t = 0 rows)");
  }
};

RecordedRun::RecordedRun(const std::filesystem::path& run_dir) : impl_(std::make_unique<Impl>(run_dir)) {}
RecordedRun::~RecordedRun() = default;

const Scenario& RecordedRun::scenario() const { return impl_->dir.scenario; }

bool RecordedRun::next(SceneSnapshot& out) {
  Impl& r = *impl_;
  if (!r.trajectory.has_row) return false;
  // Every file's rows of one sample carry the same t text (same formatter).
  const std::string t_text(r.trajectory.t_text());
  const double t = r.trajectory.in.number("t");
  const Scenario& scenario = r.dir.scenario;

  out = SceneSnapshot{};
  out.t = t;
  out.scenario = scenario.name;
  out.controller = std::string(scenario.controller.type());
  for (; r.trajectory.has_row && r.trajectory.t_text() == t_text; r.trajectory.advance()) {
    const RunCsv& c = r.trajectory.in;
    if (c.number("id") != static_cast<double>(out.uavs.size()))
      r.trajectory.fail("expected UAV id " + std::to_string(out.uavs.size()) + " (rows of a sample are ordered by id)");
    out.uavs.push_back({{c.number("x"), c.number("y"), c.number("h")}, c.number("psi"), c.number("V"),
                        c.number("hdot"), parse_mode(r.trajectory, c.text("mode"))});
  }

  if (!r.leader.has_row || r.leader.t_text() != t_text) r.leader.fail("expected the leader sample at t = " + t_text);
  out.leader = Vec3(r.leader.in.number("x"), r.leader.in.number("y"), r.leader.in.number("h"));
  r.leader.advance();

  if (!r.metrics.has_row || r.metrics.t_text() != t_text) r.metrics.fail("expected the metrics sample at t = " + t_text);
  out.order = r.metrics.in.number("order");
  out.safety = r.metrics.in.number("safety");
  r.metrics.advance();

  // Shapes from the scenario, positions as recorded.
  out.obstacles = obstacle_views(scenario.obstacles, t);
  out.ground = scenario.ground_height;
  for (std::size_t k = 0; k < out.obstacles.size(); ++k, r.obstacles.advance()) {
    const RunCsv& c = r.obstacles.in;
    if (!r.obstacles.has_row || r.obstacles.t_text() != t_text || c.text("id") != std::to_string(k))
      r.obstacles.fail("expected obstacle " + std::to_string(k) + " at t = " + t_text);
    Vec3& centre = out.obstacles[k].center;
    centre = {c.number("x"), c.number("y"), out.obstacles[k].shape == ShapeType::cylinder ? centre.z() : c.number("h")};
  }
  return true;
}

}  // namespace starling::render
