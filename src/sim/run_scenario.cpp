#include "starling/sim/run_scenario.hpp"

#include <chrono>
#include <cstdio>
#include <optional>

#include "starling/common/errors.hpp"
#include "starling/common/progress_line.hpp"
#include "starling/metrics/summary.hpp"
#include "starling/record/run_recorder.hpp"
#include "starling/sim/simulation.hpp"

namespace starling {

namespace {

using Clock = std::chrono::steady_clock;

/// Only runs longer than a second get progress: on a terminal one line
/// rewritten twice a second.
class Progress {
 public:
  Progress(const Scenario& s, bool quiet) : scenario_(s), line_(quiet, 1.0, 0.5) {}
  void update(double t, bool final = false) {
    if (final ? !line_.shown() || line_.quiet() : !line_.due()) return;
    const double elapsed = line_.elapsed();
    const double rtf = elapsed > 0 ? t / elapsed : 0.0;
    const double eta = rtf > 0 ? (scenario_.duration - t) / rtf : 0.0;
    // Two significant digits for slow runs (0.21x), whole numbers for fast ones (87x).
    char text[512];
    std::snprintf(text, sizeof text, "%s: t = %.1f / %.1f s (%3.0f%%), %.*fx real time, %.0f s left",
                  scenario_.name.c_str(), t, scenario_.duration, 100.0 * t / scenario_.duration, rtf < 10.0 ? 2 : 0,
                  rtf, eta);
    line_.print(text, final);
  }

 private:
  const Scenario& scenario_;
  ProgressLine line_;
};

nlohmann::ordered_json make_summary(const Scenario& s, const Simulation& sim, const MetricsSummary& stats,
                                    const RunResult& r) {
  nlohmann::ordered_json j;
  j["format_version"] = 1;
  j["scenario"] = s.name;
  j["controller"] = std::string(s.controller.type());
  j["profile"] = s.controller.profile;
  j["sensor"] = std::string(kSensorTypeNames[static_cast<std::size_t>(s.sensor.type)]);
  j["seed"] = s.seed;
  j["uav_count"] = s.swarm.count;
  j["obstacle_count"] = s.obstacles.size();
  j["dt"] = s.dt;
  j["steps"] = r.steps;
  j["simulated_seconds"] = r.time_reached;
  j["complete"] = r.status == RunStatus::complete;
  j["status"] = r.status == RunStatus::complete ? "complete" : r.status == RunStatus::interrupted ? "interrupted" : "fault";
  if (!r.message.empty()) j["message"] = r.message;
  nlohmann::ordered_json metrics = stats.to_json();
  for (auto& [k, v] : metrics.items()) j[k] = v;
  const LimitCounts& lim = sim.limit_counts();
  j["limit_hits"] = {{"turn_rate", lim.turn_rate}, {"speed", lim.speed}, {"climb_rate", lim.climb}};
  const PerceptionTotals per = sim.perception_totals();
  j["perception"] = {{"readings", per.readings},
                     {"returns", per.returns},
                     {"dropped_returns", per.dropped_returns},
                     {"tracks_confirmed", per.tracks_confirmed},
                     {"tracks_dropped", per.tracks_dropped}};
  j["conditions"] = std::string(kConditionsNames[static_cast<std::size_t>(s.conditions)]);
  const RadioTotals radio = sim.radio_totals();
  j["radio"] = {{"broadcasts", radio.broadcasts},
                {"in_range", radio.in_range},
                {"received", radio.received},
                {"lost", radio.lost}};
  const FaultTotals& f = sim.fault_totals();
  j["faults"] = {{"applied", f.applied}, {"radio", f.radio}, {"sensor", f.sensor}, {"stop", f.stop}};
  j["uavs_lost"] = f.stop;
  return j;
}

}  // namespace

void prepare_output_dir(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": exists and is not a directory");
    if (!fs::is_empty(dir, ec) && !force)
      throw InputError(dir.string() + ": output directory exists and is not empty; pass --force to overwrite "
                       "its run files, or choose another --out");
  } else {
    fs::create_directories(dir, ec);
    if (ec) throw InputError(dir.string() + ": cannot create output directory: " + ec.message());
  }
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  const auto start = Clock::now();
  // Built first: a scenario that cannot be set up (e.g. UAVs that do not fit
  // in their initial box) fails before any directory or file is created.
  Simulation sim(scenario, options.threads);
  if (options.watch_uav >= 0) sim.watch_rays(options.watch_uav);
  const bool write = !options.out_dir.empty();
  if (write) prepare_output_dir(options.out_dir, options.force);
  std::optional<RunRecorder> recorder;
  if (write) recorder.emplace(options.out_dir, scenario, options.record_series);
  MetricsSummary stats;
  Progress progress(scenario, options.quiet);
  RunResult result;

  auto observe = [&] {
    stats.add(sim.metrics(), sim.in_zone());
    if (recorder && sim.step_index() % scenario.record_every == 0) recorder->record(sim);
    if (options.on_step) options.on_step(sim);
  };
  observe();
  const std::int64_t steps = scenario.step_count();
  try {
    while (sim.step_index() < steps) {
      if (options.stop && options.stop->load()) {
        result.status = RunStatus::interrupted;
        result.message = "interrupted at t = " + std::to_string(sim.time()) + " s";
        break;
      }
      sim.step();
      observe();
      progress.update(sim.time());
    }
  } catch (const SimulationFault& fault) {
    result.status = RunStatus::fault;
    result.message = fault.what();
  }
  progress.update(sim.time(), true);
  result.steps = sim.step_index();
  result.time_reached = sim.time();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  nlohmann::ordered_json timing = {{"wall_seconds", result.wall_seconds},
                                   {"real_time_factor", result.wall_seconds > 0 ? result.time_reached / result.wall_seconds : 0.0},
                                   {"steps_per_second", result.wall_seconds > 0 ? result.steps / result.wall_seconds : 0.0},
                                   {"threads", options.threads}};
  result.summary = make_summary(scenario, sim, stats, result);
  if (recorder) recorder->finish(result.summary, timing);
  return result;
}

}  // namespace starling
