#include "starling/record/run_scenario.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "starling/common/errors.hpp"
#include "starling/common/progress_line.hpp"
#include "starling/metrics/summary.hpp"
#include "starling/record/run_recorder.hpp"
#include "starling/record/session_checkpoint.hpp"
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
                     {"tracks_dropped", per.tracks_dropped},
                     {"track_manoeuvres", per.track_manoeuvres}};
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

RunSession::RunSession(const Scenario& scenario, int threads)
    : start_(Clock::now()),
      sim_(std::make_unique<Simulation>(scenario, threads)),
      stats_(std::make_unique<MetricsSummary>()) {
  stats_->add(sim_->metrics(), sim_->in_zone());
}

RunSession::~RunSession() = default;

void RunSession::record_to(const std::filesystem::path& dir, bool force, bool record_series) {
  if (sim_->step_index() != 0 || recorder_) throw InputError(dir.string() + ": recording starts with the run's first step");
  prepare_output_dir(dir, force);
  recorder_ = std::make_unique<RunRecorder>(dir, sim_->scenario(), record_series);
  recorder_->record(*sim_);
}

bool RunSession::recording() const { return recorder_ != nullptr; }

SessionCheckpoint RunSession::checkpoint() const { return {sim_->snapshot(), *stats_, fault_}; }

void RunSession::restore(const SessionCheckpoint& checkpoint) {
  if (recorder_) throw InputError("restore: the run is being recorded, and its files hold one run from its start");
  if (finished_) throw InputError("restore: the run is finished");
  sim_->restore(checkpoint.state);
  *stats_ = checkpoint.stats;
  fault_ = checkpoint.fault;
}

void RunSession::on_step(std::function<void(const Simulation&)> fn) {
  on_step_ = std::move(fn);
  if (on_step_) on_step_(*sim_);
}

void RunSession::observe() {
  const auto t0 = Clock::now();
  stats_->add(sim_->metrics(), sim_->in_zone());
  const auto t1 = Clock::now();
  if (recorder_ && sim_->step_index() % sim_->scenario().record_every == 0) recorder_->record(*sim_);
  const auto t2 = Clock::now();
  statistics_seconds_ += std::chrono::duration<double>(t1 - t0).count();
  record_seconds_ += std::chrono::duration<double>(t2 - t1).count();
  if (on_step_) on_step_(*sim_);
}

void RunSession::step() {
  try {
    sim_->step();
  } catch (const SimulationFault& fault) {
    fault_ = fault.what();
    throw;
  }
  observe();
}

bool RunSession::done() const { return !fault_.empty() || sim_->step_index() >= sim_->scenario().step_count(); }

RunResult RunSession::finish(RunStatus status, std::string message, int threads) {
  if (finished_) throw std::logic_error("RunSession::finish: the run is already finished");
  finished_ = true;
  RunResult result;
  result.status = status;
  result.message = std::move(message);
  result.steps = sim_->step_index();
  result.time_reached = sim_->time();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  nlohmann::ordered_json timing = {{"wall_seconds", result.wall_seconds},
                                   {"real_time_factor", result.wall_seconds > 0 ? result.time_reached / result.wall_seconds : 0.0},
                                   {"steps_per_second", result.wall_seconds > 0 ? result.steps / result.wall_seconds : 0.0},
                                   {"threads", threads}};
  nlohmann::ordered_json& phases = timing["phase_seconds"];
  for (std::size_t p = 0; p < kStepPhaseNames.size(); ++p)
    phases[std::string(kStepPhaseNames[p])] = sim_->phase_times().seconds[p];
  phases["statistics"] = statistics_seconds_;
  phases["record"] = record_seconds_;
  result.summary = make_summary(sim_->scenario(), *sim_, *stats_, result);
  if (recorder_) recorder_->finish(result.summary, timing);
  return result;
}

RunResult run_to_end(RunSession& run, const RunOptions& options) {
  const Simulation& sim = run.simulation();
  Progress progress(sim.scenario(), options.quiet);
  RunStatus status = run.fault().empty() ? RunStatus::complete : RunStatus::fault;
  std::string message = run.fault();
  try {
    while (!run.done()) {
      if (options.stop && options.stop->load()) {
        status = RunStatus::interrupted;
        message = "interrupted at t = " + std::to_string(sim.time()) + " s";
        break;
      }
      run.step();
      progress.update(sim.time());
    }
  } catch (const SimulationFault& fault) {
    status = RunStatus::fault;
    message = fault.what();
  }
  progress.update(sim.time(), true);
  return run.finish(status, std::move(message), options.threads);
}

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  // The simulation is built first: a scenario that cannot be set up (e.g. UAVs
  // that do not fit in their initial box) fails before any directory or file is created.
  RunSession run(scenario, options.threads);
  if (options.watch_uav >= 0) run.simulation().watch_rays(options.watch_uav);
  if (!options.out_dir.empty()) run.record_to(options.out_dir, options.force, options.record_series);
  if (options.on_step) run.on_step(options.on_step);
  return run_to_end(run, options);
}

}  // namespace starling
