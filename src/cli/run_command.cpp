// `starling run SCENARIO [--out DIR] [--set k=v ...] [--controller T] [--seed N] ...`

#include <atomic>
#include <csignal>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/frame_output.hpp"
#include "starling/record/run_scenario.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::cli {

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

struct RunArgs {
  std::string scenario;
  std::string out;
  std::vector<std::string> sets;
  std::string controller;
  std::string sensor;
  std::string conditions;
  long long seed = -1;
  int threads = 0;
  bool force = false;
  bool quiet = false;
} g_run;
FrameArgs g_frames;  // --frames and the options beside it (docs/RENDERING.md)

int run_command() {
  std::vector<Override> overrides;
  for (const auto& s : g_run.sets) overrides.push_back(Override::parse(s));
  if (!g_run.controller.empty())
    overrides.push_back({"controller.type", g_run.controller, "--controller " + g_run.controller});
  if (!g_run.sensor.empty()) overrides.push_back({"sensor.type", g_run.sensor, "--sensor " + g_run.sensor});
  if (!g_run.conditions.empty())
    overrides.push_back({"conditions", g_run.conditions, "--conditions " + g_run.conditions});
  if (g_run.seed >= 0) overrides.push_back({"seed", std::to_string(g_run.seed), "--seed " + std::to_string(g_run.seed)});
  const Scenario scenario = load_scenario(g_run.scenario, overrides);

  RunOptions options;
  options.out_dir = g_run.out.empty() ? std::filesystem::path("out") / scenario.name : std::filesystem::path(g_run.out);
  options.force = g_run.force;
  options.quiet = g_run.quiet;
  options.threads = g_run.threads;
  options.stop = &g_stop;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  RunFrames frames(g_frames, scenario, options.out_dir, g_run.force, g_run.quiet);
  frames.attach(options);

  const RunResult r = run_scenario(scenario, options);
  const int frames_code = frames.finish();
  switch (r.status) {
    case RunStatus::complete:
      if (!g_run.quiet)
        std::cerr << scenario.name << ": " << r.steps << " steps, " << r.time_reached << " s simulated in "
                  << r.wall_seconds << " s; outputs in " << options.out_dir.string() << "\n";
      return frames_code;
    case RunStatus::interrupted:
      std::cerr << "interrupted: records up to t = " << r.time_reached << " s kept in " << options.out_dir.string()
                << " (summary.json has \"complete\": false)\n";
      return kExitInterrupted;
    case RunStatus::fault:
      std::cerr << "error: " << r.message << "; records up to t = " << r.time_reached << " s kept in "
                << options.out_dir.string() << "\n";
      return kExitFault;
  }
  return kExitInternal;
}

}  // namespace

void add_run_command(CLI::App& app) {
  CLI::App* run = app.add_subcommand("run", "Run a scenario headless and record its outputs (docs/FORMATS.md)");
  run->add_option("scenario", g_run.scenario, "Scenario YAML file (docs/SCENARIOS.md)")->required();
  run->add_option("--out,-o", g_run.out, "Output directory (default: out/<scenario name>)");
  run->add_option("--set", g_run.sets, "Override a scenario value: key.path=value (repeatable)");
  run->add_option("--controller", g_run.controller, "Override controller.type");
  run->add_option("--sensor", g_run.sensor, "Override sensor.type (raycast | oracle)");
  run->add_option("--conditions", g_run.conditions,
                  "Override the conditions preset (ideal | realistic); keys in the file still override it");
  run->add_option("--seed", g_run.seed, "Override the scenario seed")->check(CLI::NonNegativeNumber);
  run->add_option("--threads,-j", g_run.threads, "Worker threads (default 0: all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  run->add_flag("--force,-f", g_run.force, "Write into a non-empty output directory");
  run->add_flag("--quiet,-q", g_run.quiet, "No progress output");
#ifdef STARLING_HAVE_RENDER
  run->add_option("--frames", g_frames.dir, "Write PNG frames of the run into DIR (docs/RENDERING.md)");
  run->add_option("--watch-uav", g_frames.watch_uav, "Draw this UAV's ray fan in the frames")
      ->check(CLI::NonNegativeNumber);
  add_frame_options(*run, g_frames);
#endif
  run->callback([] { set_exit_code(run_command()); });
}

}  // namespace starling::cli
