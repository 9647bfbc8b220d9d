#include "starling/render/recorded_run.hpp"

#include <charconv>
#include <fstream>
#include <string>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/record/run_recorder.hpp"
#include "starling/render/snapshot_from_simulation.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::render {

namespace {

/// One CSV file read line by line, with a one-row look-ahead.
class CsvStream {
 public:
  CsvStream(const std::filesystem::path& file, const char* header) : file_(file), in_(file) {
    if (!in_) throw InputError(file.string() + ": missing (is this a run directory written by `starling run`?)");
    std::string line;
    if (!std::getline(in_, line) || line != header)
      throw InputError(file.string() + ":1: expected the header '" + std::string(header) + "'");
    line_ = 1;
    advance();
  }

  bool has_row() const { return has_row_; }
  const std::vector<std::string>& row() const { return cells_; }
  void advance() {
    std::string line;
    has_row_ = false;
    while (std::getline(in_, line)) {
      ++line_;
      if (line.empty()) continue;
      split(line);
      has_row_ = true;
      return;
    }
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_.string() + ":" + std::to_string(line_) + ": " + what);
  }
  void expect_columns(std::size_t n) const {
    if (cells_.size() != n) fail("expected " + std::to_string(n) + " columns, found " + std::to_string(cells_.size()));
  }
  double number(std::size_t column) const {
    const std::string& s = cells_[column];
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size()) fail("'" + s + "' is not a number");
    return v;
  }

 private:
  void split(const std::string& line) {
    cells_.clear();
    std::size_t start = 0;
    for (;;) {
      const auto comma = line.find(',', start);
      cells_.push_back(line.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  std::filesystem::path file_;
  std::ifstream in_;
  std::size_t line_ = 0;
  bool has_row_ = false;
  std::vector<std::string> cells_;
};

Mode parse_mode(const CsvStream& csv, const std::string& s) {
  for (std::size_t m = 0; m < kModeNames.size(); ++m)
    if (s == kModeNames[m]) return static_cast<Mode>(m);
  csv.fail("unknown mode '" + s + "'");
}

}  // namespace

struct RecordedRun::Impl {
  Scenario scenario;
  CsvStream trajectory, leader, obstacles, metrics;

  explicit Impl(const std::filesystem::path& dir)
      : scenario(load(dir / "scenario.yaml")),
        trajectory(dir / "trajectory.csv", kTrajectoryHeader),
        leader(dir / "leader.csv", kLeaderHeader),
        obstacles(dir / "obstacles.csv", kObstaclesHeader),
        metrics(dir / "metrics.csv", kMetricsHeader) {}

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
  if (!r.trajectory.has_row()) return false;
  // Every file's rows of one sample carry the same t text (same formatter).
  const std::string t_text = r.trajectory.row()[0];
  const double t = r.trajectory.number(0);

  out = SceneSnapshot{};
  out.t = t;
  out.scenario = r.scenario.name;
  out.controller = std::string(r.scenario.controller.type());
  for (; r.trajectory.has_row() && r.trajectory.row()[0] == t_text; r.trajectory.advance()) {
    const CsvStream& c = r.trajectory;
    c.expect_columns(9);
    if (c.number(1) != static_cast<double>(out.uavs.size()))
      c.fail("expected UAV id " + std::to_string(out.uavs.size()) + " (rows of a sample are ordered by id)");
    out.uavs.push_back({{c.number(2), c.number(3), c.number(4)}, c.number(5), c.number(6), c.number(7),
                        parse_mode(c, c.row()[8])});
  }

  if (!r.leader.has_row() || r.leader.row()[0] != t_text) r.leader.fail("expected the leader sample at t = " + t_text);
  r.leader.expect_columns(7);
  out.leader = Vec3(r.leader.number(1), r.leader.number(2), r.leader.number(3));
  r.leader.advance();

  if (!r.metrics.has_row() || r.metrics.row()[0] != t_text) r.metrics.fail("expected the metrics sample at t = " + t_text);
  r.metrics.expect_columns(12);
  out.order = r.metrics.number(1);
  out.safety = r.metrics.number(2);
  r.metrics.advance();

  // Shapes from the scenario, positions as recorded.
  out.obstacles = obstacle_views(r.scenario.obstacles, t);
  for (std::size_t k = 0; k < out.obstacles.size(); ++k, r.obstacles.advance()) {
    const CsvStream& c = r.obstacles;
    if (!c.has_row() || c.row()[0] != t_text || c.row().size() < 2 || c.row()[1] != std::to_string(k))
      c.fail("expected obstacle " + std::to_string(k) + " at t = " + t_text);
    c.expect_columns(8);
    Vec3& centre = out.obstacles[k].center;
    centre = {c.number(3), c.number(4), out.obstacles[k].shape == ShapeType::cylinder ? centre.z() : c.number(5)};
  }
  return true;
}

}  // namespace starling::render
