#include "starling/report/report.hpp"

#include <algorithm>

#include "starling/common/number_format.hpp"
#include "starling/record/atomic_file.hpp"

namespace starling::report {

namespace {

std::string n(double v) { return format_double(v); }

std::string vec3(const Vec3& v) {
  std::string s = "[";  // appended step by step: GCC 12 gives a false -Wrestrict on "[" + s + ...
  s += n(v.x());
  s += ", ";
  s += n(v.y());
  s += ", ";
  s += n(v.z());
  s += ']';
  return s;
}

std::string leader_velocity(const LeaderConfig& l) {
  std::string s = "[";
  for (std::size_t k = 0; k < 3; ++k)
    s += (k ? ", " : "") + (l.velocity[k].is_expression ? l.velocity[k].expression : n(l.velocity[k].value));
  return s + "] m/s";
}

std::string obstacles_text(const Scenario& s) {
  if (s.obstacles.empty()) return "none";
  std::size_t count[3] = {0, 0, 0}, moving = 0;
  for (const ObstacleSpec& o : s.obstacles) {
    ++count[static_cast<int>(o.shape)];
    moving += o.motion.type != MotionType::fixed;
  }
  std::string text = std::to_string(s.obstacles.size()) + " (";
  bool first = true;
  for (int k = 0; k < 3; ++k)
    if (count[k]) {
      text += (first ? "" : ", ") + std::to_string(count[k]) + " " + std::string(kShapeNames[k]) +
              (count[k] > 1 ? "s" : "");
      first = false;
    }
  return text + "; " + std::to_string(moving) + " moving)";
}

std::string seeds_text(const std::vector<std::uint64_t>& seeds) {
  if (seeds.size() == 1) return std::to_string(seeds[0]);
  return std::to_string(seeds.front()) + " to " + std::to_string(seeds.back());
}

std::string metric_label(const MetricDef& m) {
  return std::string(m.label) + (m.unit().empty() ? "" : " (" + std::string(m.unit()) + ")");
}

void scenario_section(Document& d, const ComparisonData& c) {
  const Scenario& s = *c.scenario;
  d.heading(2, "Scenario");
  std::vector<std::string> items = {
      "name: `" + s.name + "`, " + n(s.duration) + " s at dt = " + n(s.dt) + " s, recorded every " +
          std::to_string(s.record_every) + " steps",
      "swarm: " + std::to_string(s.swarm.count) + " UAVs, radio range " + n(s.radio.range) + " m, initial box x " +
          n(s.swarm.init.x.lo) + " to " + n(s.swarm.init.x.hi) + ", y " + n(s.swarm.init.y.lo) + " to " +
          n(s.swarm.init.y.hi) + ", h " + n(s.swarm.init.h.lo) + " to " + n(s.swarm.init.h.hi) + " m",
      "virtual leader: start " + vec3(s.leader.start) + " m, velocity " + leader_velocity(s.leader) +
          (s.leader.stop_at ? ", stops at " + vec3(*s.leader.stop_at) + " m" : std::string()),
      "obstacles: " + obstacles_text(s) + "; safety margin " + n(s.safety_margin) + " m, virtual zone " +
          n(s.virtual_zone_clearance) + " m from the surface",
      "sensor: " + std::string(kSensorTypeNames[static_cast<int>(s.sensor.type)]) + ", range " + n(s.sensor.range) +
          " m, " + std::to_string(s.sensor.azimuth_rays) + " x " + std::to_string(s.sensor.elevation_rays) +
          " rays at " + n(s.sensor.rate_hz) + " Hz",
      "controllers: " + c.labels[0] + " (proposed, left) and " + c.labels[1] + " (baseline, right), seeds " +
          seeds_text(c.seeds) + " for both",
  };
  if (!c.overrides.empty()) {
    std::string o;
    for (const auto& a : c.overrides) o += (o.empty() ? "`" : ", `") + a + "`";
    items.push_back("overrides: " + o);
  }
  d.bullets(items);
}

void claims_section(Document& d, const ComparisonData& c) {
  d.heading(2, "The paper's claims in this run");
  std::vector<std::string> items;
  for (const Claim& claim : c.claims) items.push_back(claim.sentence);
  d.bullets(items);
  d.paragraph("How they are judged (numbers from the runs below, none written in advance):");
  d.bullets(claim_rules());
}

void metrics_section(Document& d, const ComparisonData& c) {
  d.heading(2, "Metrics");
  d.paragraph(
      "Mean, min and max over the seeds. Statistics come from each run's `summary.json` (over every step); "
      "the avoidance window and the order within it from its `metrics.csv` (recorded samples). "
      "`n/a`: undefined (e.g. no obstacle in range).");
  Table t;
  t.header = {"metric"};
  for (const auto& label : c.labels)
    for (const char* what : {"mean", "min", "max"}) t.header.push_back(label + " " + what);
  t.right_aligned.assign(t.header.size(), true);
  t.right_aligned[0] = false;
  for (const MetricDef& m : metric_defs()) {
    std::vector<std::string> row = {metric_label(m)};
    for (const auto& runs : c.stats) {
      const Spread s = spread(runs, m.key);
      // Means of counts get one decimal: 0.5 contacts per run is information.
      const int mean_decimals = m.decimals == 0 ? 1 : m.decimals;
      row.push_back(s.count ? format_fixed(s.mean, mean_decimals) : "n/a");
      row.push_back(s.count ? format_fixed(s.min, m.decimals) : "n/a");
      row.push_back(s.count ? format_fixed(s.max, m.decimals) : "n/a");
    }
    t.rows.push_back(std::move(row));
  }
  d.table(std::move(t));
}

void figures_section(Document& d, const ComparisonData& c) {
  d.heading(2, "Figures");
  d.paragraph("Side-by-side figures show seed " + std::to_string(c.seeds.front()) + ": (a) " + c.labels[0] +
              " on the left, (b) " + c.labels[1] +
              " on the right, on shared axes. Time series of every seed are overlaid, the first seed drawn thicker.");
  for (const auto& [id, path] : c.figures) {
    const FigureInfo& f = figure_info(id);
    d.heading(3, std::string(f.title));
    d.figure(path, std::string(f.caption) + " (" +
                       (f.paper.starts_with("(") ? std::string("not in the paper") : "paper " + std::string(f.paper)) +
                       "; " + (f.overlay_in_compare ? "all seeds overlaid" : "side by side") + ").");
  }
}

void runs_section(Document& d, const ComparisonData& c) {
  d.heading(2, "Runs");
  std::vector<std::string> items;
  for (std::size_t ci = 0; ci < c.stats.size(); ++ci)
    for (std::size_t k = 0; k < c.stats[ci].size(); ++k) {
      const RunStats& r = c.stats[ci][k];
      items.push_back(c.labels[ci] + ", seed " + std::to_string(r.seed) + ": `" + c.run_dirs[ci][k] + "`, " + r.status +
                      (r.window.found ? ", avoidance window " + format_fixed(r.window.t0, 1) + " to " +
                                            format_fixed(r.window.t1, 1) + " s"
                                      : ", no avoidance window"));
    }
  d.bullets(items);
  d.paragraph("Per-run values (the table above aggregates these):");
  Table t;
  t.header = {"metric"};
  for (std::size_t ci = 0; ci < c.stats.size(); ++ci)
    for (const RunStats& r : c.stats[ci]) t.header.push_back(c.controllers[ci] + " s" + std::to_string(r.seed));
  t.right_aligned.assign(t.header.size(), true);
  t.right_aligned[0] = false;
  for (const MetricDef& m : metric_defs()) {
    std::vector<std::string> row = {metric_label(m)};
    for (const auto& runs : c.stats)
      for (const RunStats& r : runs) row.push_back(format_fixed(r.value(m.key), m.decimals));
    t.rows.push_back(std::move(row));
  }
  d.table(std::move(t));
}

}  // namespace

Document comparison_report(const ComparisonData& c) {
  Document d;
  d.heading(1, c.scenario->name + ": " + c.controllers[0] + " against " + c.controllers[1]);
  d.paragraph("Written by `starling compare` " + std::string(STARLING_VERSION) + "; regenerate with `" + c.command +
              "`. Figures are in `figures/`, each run's files in `runs/`.");
  scenario_section(d, c);
  claims_section(d, c);
  metrics_section(d, c);
  figures_section(d, c);
  runs_section(d, c);
  return d;
}

void write_report(const Document& doc, const std::filesystem::path& dir) {
  // HTML first: it reads the figures, the step most likely to fail.
  const std::string html = to_html(doc, dir);
  write_file_atomically(dir / "report.md", to_markdown(doc));
  write_file_atomically(dir / "report.html", html);
}

}  // namespace starling::report
