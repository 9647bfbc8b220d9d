#include "starling/report/compare.hpp"

#include <chrono>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/report/claims.hpp"
#include "starling/report/figure_data.hpp"
#include "starling/report/figures.hpp"
#include "starling/report/plot_run.hpp"
#include "starling/report/report.hpp"
#include "starling/report/run_data.hpp"
#include "starling/report/run_stats.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/run_scenario.hpp"

namespace starling::report {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string regenerate_command(const CompareOptions& o, const std::string& out_dir) {
  std::ostringstream s;
  s << "starling compare " << o.scenario_path << " --seeds " << o.seeds;
  if (o.first_seed != 1) s << " --first-seed " << o.first_seed;
  s << " --controllers " << o.controllers[0] << "," << o.controllers[1];
  for (const auto& a : o.sets) s << " --set " << a;
  s << " --size " << o.size.width << "x" << o.size.height << " --out " << out_dir;
  return s.str();
}

void check_options(const CompareOptions& o) {
  if (o.controllers.size() != 2)
    throw InputError(
        "--controllers: expected two controller types, proposed then baseline (e.g. starling,olfati_saber)");
  if (o.controllers[0] == o.controllers[1])
    throw InputError("--controllers: expected two different controller types, got " + o.controllers[0] + " twice");
  if (o.seeds < 1) throw InputError("--seeds: expected at least 1");
}

}  // namespace

CompareResult run_compare(const CompareOptions& o, std::ostream& progress) {
  const auto t_start = Clock::now();
  check_options(o);
  std::vector<Override> base;
  for (const auto& a : o.sets) base.push_back(Override::parse(a));

  // Every scenario is loaded (and so validated) before anything runs or is written.
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.seeds; ++k) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
  std::vector<std::vector<Scenario>> scenarios(2);
  for (int c = 0; c < 2; ++c)
    for (std::uint64_t seed : seeds) {
      std::vector<Override> ov = base;
      ov.push_back({"controller.type", o.controllers[c], "--controllers " + o.controllers[0] + "," + o.controllers[1]});
      ov.push_back({"seed", std::to_string(seed)});
      scenarios[c].push_back(load_scenario(o.scenario_path, ov));
    }
  gnuplot_executable();  // missing gnuplot should not cost a whole set of runs first

  CompareResult result;
  const std::string out_text = o.out_dir.empty() ? "out/compare_" + scenarios[0][0].name : o.out_dir;
  result.out_dir = out_text;
  prepare_output_dir(result.out_dir, o.force);

  // Runs, one after the other; each run uses `threads` workers.
  std::vector<std::vector<std::string>> run_dirs(2);
  const int total = 2 * o.seeds;
  int done = 0;
  for (int c = 0; c < 2; ++c)
    for (std::size_t k = 0; k < seeds.size(); ++k) {
      const std::string rel = "runs/" + o.controllers[c] + "/seed_" + std::to_string(seeds[k]);
      run_dirs[c].push_back(rel);
      RunOptions ro;
      ro.out_dir = result.out_dir / rel;
      ro.force = o.force;
      ro.quiet = true;
      ro.threads = o.threads;
      ro.stop = o.stop;
      std::filesystem::create_directories(ro.out_dir.parent_path());
      if (!o.quiet)
        progress << "compare: run " << ++done << "/" << total << ": " << o.controllers[c] << " seed " << seeds[k]
                 << " ..." << std::flush;
      const RunResult r = run_scenario(scenarios[c][k], ro);
      if (r.status == RunStatus::interrupted) {
        if (!o.quiet) progress << " interrupted\n";
        result.status = CompareStatus::interrupted;
        result.wall_seconds = seconds_since(t_start);
        return result;
      }
      if (r.status == RunStatus::fault) ++result.incomplete_runs;
      if (!o.quiet)
        progress << " " << (r.status == RunStatus::fault ? "FAULT (" + r.message + ")" : std::string("done")) << ", "
                 << std::fixed << std::setprecision(1) << r.time_reached << " s simulated in " << r.wall_seconds
                 << " s\n"
                 << std::defaultfloat;
    }

  // Read everything back from the recorded files: the report is built from what a user can inspect.
  std::vector<std::vector<RunData>> runs(2);
  std::vector<std::vector<RunStats>> stats(2);
  for (int c = 0; c < 2; ++c)
    for (const auto& rel : run_dirs[c]) {
      runs[c].push_back(load_run(result.out_dir / rel));
      stats[c].push_back(run_stats(runs[c].back()));
    }

  if (!o.quiet) progress << "compare: drawing figures\n";
  const std::filesystem::path fig_dir = result.out_dir / "figures";
  std::filesystem::create_directories(fig_dir);
  ScratchDir scratch(result.out_dir, "figures");
  const RunData &left = runs[0][0], &right = runs[1][0];
  const Extent extent = flight_extent({&left, &right});
  std::vector<std::vector<PlotRun>> groups(2);
  SeriesRanges first_seed_ranges, all_ranges;
  for (int c = 0; c < 2; ++c)
    for (std::size_t k = 0; k < runs[c].size(); ++k) {
      PlotRun pr{&runs[c][k], "c" + std::to_string(c) + "_s" + std::to_string(seeds[k])};
      const SeriesRanges r = write_figure_data(runs[c][k], extent, scratch.path(), pr.tag);
      if (c == 0 && k == 0)
        first_seed_ranges = all_ranges = r;
      else
        all_ranges.merge(r);
      if (k == 0 && c == 1) first_seed_ranges.merge(r);
      groups[c].push_back(pr);
    }
  std::vector<FigureScript> scripts;
  std::vector<std::pair<FigureId, std::string>> figures;
  for (const FigureInfo& f : figure_list()) {
    scripts.push_back({std::string(f.name), f.overlay_in_compare ? overlay_script(f.id, groups, all_ranges)
                                                                 : side_by_side_script(f.id, groups[0][0], groups[1][0],
                                                                                       extent, first_seed_ranges)});
    figures.emplace_back(f.id, "figures/" + std::string(f.name) + ".png");
  }
  render_figures(scripts, o.size, scratch, fig_dir);

  if (o.plot_runs) {
    if (!o.quiet) progress << "compare: drawing each run's own figures\n";
    for (int c = 0; c < 2; ++c)
      for (const RunData& r : runs[c]) plot_run(r, r.dir / "plots", o.size);
  }

  ComparisonData data;
  data.command = regenerate_command(o, out_text);
  data.scenario = &left.scenario;
  data.overrides = o.sets;
  data.controllers = o.controllers;
  data.labels = {left.controller_label(), right.controller_label()};
  data.seeds = seeds;
  data.stats = stats;
  data.run_dirs = run_dirs;
  data.claims = judge_claims(stats[0], stats[1], left.uav_count, left.scenario.obstacles.size());
  data.figures = figures;
  write_report(comparison_report(data), result.out_dir);

  result.status = result.incomplete_runs ? CompareStatus::runs_incomplete : CompareStatus::complete;
  result.wall_seconds = seconds_since(t_start);
  if (!o.quiet) {
    for (const Claim& c : data.claims) progress << "  " << c.sentence << "\n";
    progress << "compare: report in " << (result.out_dir / "report.md").string() << " and report.html (" << std::fixed
             << std::setprecision(1) << result.wall_seconds << " s)\n"
             << std::defaultfloat;
  }
  return result;
}

}  // namespace starling::report
