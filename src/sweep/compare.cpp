#include "starling/sweep/compare.hpp"

#include <chrono>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

#include "starling/common/errors.hpp"
#include "starling/common/file_text.hpp"
#include "starling/record/run_scenario.hpp"
#include "starling/report/claims.hpp"
#include "starling/report/figure_data.hpp"
#include "starling/report/figures.hpp"
#include "starling/report/plot_run.hpp"
#include "starling/report/report.hpp"
#include "starling/report/run_data.hpp"
#include "starling/report/run_stats.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sweep/executor.hpp"
#include "starling/sweep/progress.hpp"
#include "starling/sweep/sweep.hpp"

namespace starling::sweep {

using namespace report;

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

/// The comparison as a sweep: one base scenario, the two controllers, the
/// seeds, `--set` as fixed overrides; runs controller by controller, seed by seed.
struct CompareRuns {
  SweepSpec spec;
  std::vector<RunSpec> list;  ///< RunSpec::point is the controller's index (0 proposed, 1 baseline)
};

CompareRuns compare_runs(const CompareOptions& o, const std::vector<Override>& base,
                         const std::vector<std::uint64_t>& seeds, const std::string& scenario_name) {
  CompareRuns plan;
  plan.spec.file = o.scenario_path;
  plan.spec.bases.push_back({o.scenario_path, o.scenario_path, read_file_text(o.scenario_path).value_or(""), {}});
  plan.spec.controllers = o.controllers;
  plan.spec.seeds = seeds;
  for (const Override& ov : base) plan.spec.set.push_back({ov, {}});
  const std::string flag = "--controllers " + o.controllers[0] + "," + o.controllers[1];
  for (std::size_t c = 0; c < 2; ++c)
    for (std::uint64_t seed : seeds) {
      RunSpec r;
      r.index = plan.list.size();
      r.scenario = scenario_name;
      r.controller = o.controllers[c];
      r.seed = seed;
      r.point = c;
      r.overrides = base;
      r.overrides.push_back({"controller.type", o.controllers[c], flag});
      r.overrides.push_back({"seed", std::to_string(seed)});
      plan.list.push_back(std::move(r));
    }
  return plan;
}

/// Where a run's files are kept, relative to the comparison's directory.
std::string kept_run_dir(const RunSpec& r) { return "runs/" + r.controller + "/seed_" + std::to_string(r.seed); }

struct RunsOutcome {
  bool interrupted = false;
  int faults = 0;  ///< runs stopped by a numerical fault (the report marks them)
};

/// Runs every run of the plan on the sweep's executor, keeping each run's files.
/// @throws std::runtime_error naming the first run that was lost (e.g. its disk filled up).
RunsOutcome execute_runs(const CompareRuns& plan, const CompareOptions& o, const std::filesystem::path& out_dir) {
  ExecutorOptions ex;
  ex.jobs = resolve_jobs(o.jobs);
  ex.keep_runs = true;
  ex.keep_dir = [&](const RunSpec& r) { return out_dir / kept_run_dir(r); };
  ex.stop = o.stop;
  for (const std::string& c : o.controllers) std::filesystem::create_directories(out_dir / "runs" / c);
  std::vector<const RunSpec*> todo;
  for (const RunSpec& r : plan.list) todo.push_back(&r);
  SweepProgress bar(todo.size(), 0, o.quiet);
  RunsOutcome outcome;
  std::size_t done = 0;
  std::string lost;
  execute_threaded(plan.spec, todo, ex, [&](const RunSpec& run, RunRow&& row) {
    if (row.status == RowStatus::interrupted) outcome.interrupted = true;
    if (row.status == RowStatus::fault) ++outcome.faults;
    if ((row.status == RowStatus::lost || row.status == RowStatus::error) && lost.empty())
      lost = kept_run_dir(run) + ": " + row.message;
    bar.update(++done, static_cast<std::size_t>(outcome.faults));
  });
  if (o.stop && o.stop->load()) outcome.interrupted = true;
  if (outcome.interrupted) return outcome;
  if (!lost.empty()) throw std::runtime_error("compare: a run was lost: " + lost);
  bar.finish(done, static_cast<std::size_t>(outcome.faults));
  return outcome;
}

/// The comparison's figures in DIR/figures/ (the first seed side by side, or every seed
/// overlaid); returns each figure with its path relative to DIR.
std::vector<std::pair<FigureId, std::string>> draw_figures(const std::vector<std::vector<RunData>>& runs,
                                                           const std::vector<std::uint64_t>& seeds,
                                                           const std::filesystem::path& out_dir, const FigureSize& size) {
  const std::filesystem::path fig_dir = out_dir / "figures";
  std::filesystem::create_directories(fig_dir);
  ScratchDir scratch(out_dir, "figures");
  const RunData &left = runs[0][0], &right = runs[1][0];
  const Extent extent = flight_extent({&left, &right});
  std::vector<std::vector<PlotRun>> groups(2);
  SeriesRanges first_seed_ranges, all_ranges;
  for (int c = 0; c < 2; ++c)
    for (std::size_t k = 0; k < runs[c].size(); ++k) {
      std::string tag = "c";  // not "c" + ...: GCC 12's false -Wrestrict
      tag += std::to_string(c);
      tag += "_s";
      tag += std::to_string(seeds[k]);
      PlotRun pr{&runs[c][k], tag};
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
  render_figures(scripts, size, scratch, fig_dir);
  return figures;
}

}  // namespace

CompareResult run_compare(const CompareOptions& o, std::ostream& progress) {
  const auto t_start = Clock::now();
  check_options(o);
  std::vector<Override> base;
  for (const auto& a : o.sets) base.push_back(Override::parse(a));

  // Every run's scenario is loaded (and so validated) before anything runs or is written.
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < o.seeds; ++k) seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
  const std::string name = load_scenario(o.scenario_path, base).name;  // the file itself: missing, unreadable, bad
  const CompareRuns plan = compare_runs(o, base, seeds, name);
  for (const RunSpec& r : plan.list) load_run_scenario(plan.spec, r);
  report::gnuplot_executable();  // missing gnuplot should not cost a whole set of runs first

  CompareResult result;
  const std::string out_text = o.out_dir.empty() ? "out/compare_" + name : o.out_dir;
  result.out_dir = out_text;
  prepare_output_dir(result.out_dir, o.force);

  std::vector<std::vector<std::string>> run_dirs(2);
  for (const RunSpec& r : plan.list) run_dirs[r.point].push_back(kept_run_dir(r));
  const RunsOutcome ran = execute_runs(plan, o, result.out_dir);
  if (ran.interrupted) {
    result.status = CompareStatus::interrupted;
    result.wall_seconds = seconds_since(t_start);
    return result;
  }
  result.incomplete_runs = ran.faults;

  // Read everything back from the recorded files: the report is built from what a user can inspect.
  std::vector<std::vector<RunData>> runs(2);
  std::vector<std::vector<RunStats>> stats(2);
  for (int c = 0; c < 2; ++c)
    for (const auto& rel : run_dirs[c]) {
      runs[c].push_back(load_run(result.out_dir / rel));
      stats[c].push_back(run_stats(runs[c].back()));
    }

  if (!o.quiet) progress << "compare: drawing figures\n";
  const std::vector<std::pair<FigureId, std::string>> figures = draw_figures(runs, seeds, result.out_dir, o.size);
  const RunData &left = runs[0][0], &right = runs[1][0];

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

}  // namespace starling::sweep
