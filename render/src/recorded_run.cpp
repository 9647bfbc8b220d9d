#include "starling/render/recorded_run.hpp"

#include <string>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/record/run_recorder.hpp"
#include "starling/report/csv_reader.hpp"
#include "starling/report/run_summary.hpp"
#include "starling/render/snapshot_from_simulation.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::render {

namespace {

using report::CsvReader;

/// A run file read through the shared strict reader, with a one-row look-ahead.
struct CsvStream {
  CsvReader in;
  bool has_row;
  CsvStream(const std::filesystem::path& file, std::vector<std::string> columns)
      : in(checked(file), std::move(columns)), has_row(in.next()) {}
  void advance() { has_row = in.next(); }
  std::string_view t_text() const { return in.text(0); }
  /// Fails at the current row, or after the last line when the file has ended.
  [[noreturn]] void fail(const std::string& what) const { in.fail(what); }

  static const std::filesystem::path& checked(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw InputError(file.string() + ": missing (is this a run directory written by `starling run`?)");
    return file;
  }
};

Mode parse_mode(const CsvStream& csv, std::string_view s) {
  for (std::size_t m = 0; m < kModeNames.size(); ++m)
    if (s == kModeNames[m]) return static_cast<Mode>(m);
  csv.fail("unknown mode '" + std::string(s) + "'");
}

}  // namespace

struct RecordedRun::Impl {
  Scenario scenario;
  nlohmann::json summary;  // read for its checks: format version, fields
  CsvStream trajectory, leader, obstacles, metrics;

  explicit Impl(const std::filesystem::path& dir)
      : scenario(load(dir / "scenario.yaml")),
        summary(report::read_run_summary(dir / "summary.json")),
        trajectory(dir / "trajectory.csv", {"t", "id", "x", "y", "h", "psi", "V", "hdot", "mode"}),
        leader(dir / "leader.csv", {"t", "x", "y", "h"}),
        obstacles(dir / "obstacles.csv", {"t", "id", "x", "y", "h"}),
        metrics(dir / "metrics.csv", {"t", "order", "safety"}) {
    if (!trajectory.has_row)
      throw InputError((dir / "trajectory.csv").string() + ": no samples (expected at least the t = 0 rows)");
  }

  static Scenario load(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      throw InputError(file.string() + ": missing (is this a run directory written by `starling run`?)");
    return load_scenario(file.string());
  }
};

RecordedRun::RecordedRun(const std::filesystem::path& run_dir) : impl_(std::make_unique<Impl>(run_dir)) {}
RecordedRun::~RecordedRun() = default;

const Scenario& RecordedRun::scenario() const { return impl_->scenario; }

bool RecordedRun::next(SceneSnapshot& out) {
  Impl& r = *impl_;
  if (!r.trajectory.has_row) return false;
  // Every file's rows of one sample carry the same t text (same formatter).
  const std::string t_text(r.trajectory.t_text());
  const double t = r.trajectory.in.number(0);

  out = SceneSnapshot{};
  out.t = t;
  out.scenario = r.scenario.name;
  out.controller = std::string(r.scenario.controller.type());
  for (; r.trajectory.has_row && r.trajectory.t_text() == t_text; r.trajectory.advance()) {
    const CsvReader& c = r.trajectory.in;
    if (c.number(1) != static_cast<double>(out.uavs.size()))
      c.fail("expected UAV id " + std::to_string(out.uavs.size()) + " (rows of a sample are ordered by id)");
    out.uavs.push_back({{c.number(2), c.number(3), c.number(4)}, c.number(5), c.number(6), c.number(7),
                        parse_mode(r.trajectory, c.text(8))});
  }

  if (!r.leader.has_row || r.leader.t_text() != t_text) r.leader.fail("expected the leader sample at t = " + t_text);
  out.leader = Vec3(r.leader.in.number(1), r.leader.in.number(2), r.leader.in.number(3));
  r.leader.advance();

  if (!r.metrics.has_row || r.metrics.t_text() != t_text) r.metrics.fail("expected the metrics sample at t = " + t_text);
  out.order = r.metrics.in.number(1);
  out.safety = r.metrics.in.number(2);
  r.metrics.advance();

  // Shapes from the scenario, positions as recorded.
  out.obstacles = obstacle_views(r.scenario.obstacles, t);
  for (std::size_t k = 0; k < out.obstacles.size(); ++k, r.obstacles.advance()) {
    const CsvReader& c = r.obstacles.in;
    if (!r.obstacles.has_row || r.obstacles.t_text() != t_text || c.text(1) != std::to_string(k))
      c.fail("expected obstacle " + std::to_string(k) + " at t = " + t_text);
    Vec3& centre = out.obstacles[k].center;
    centre = {c.number(2), c.number(3), out.obstacles[k].shape == ShapeType::cylinder ? centre.z() : c.number(4)};
  }
  return true;
}

}  // namespace starling::render
