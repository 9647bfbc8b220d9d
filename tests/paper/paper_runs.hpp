#pragma once
// Runs behind the paper-claims tests (tests/paper/claims_test.cpp): shipped
// scenarios run in-process with starling::Simulation, reduced to the numbers
// the claims need. ctest runs every test in its own process, so the numbers
// of each run are cached on disk (the test's working directory,
// paper_cache/), keyed by the resolved scenario and the test binary, so that
// the five claims share one set of simulations. A rebuilt binary or a changed
// scenario gives new keys, so a stale result is never reused.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "starling/common/errors.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/simulation.hpp"
#include "support/test_support.hpp"

namespace starling::paper {

inline constexpr int kSeeds[] = {1, 2, 3, 4, 5};

struct RunSpec {
  std::string scenario;    ///< shipped scenario name
  std::string controller;  ///< starling | olfati_saber
  std::string profile;     ///< starling profile, "" for the baseline
  std::string sensor;      ///< raycast | oracle
  int seed = 1;
};

/// The numbers of one run (over every step, as summary.json counts them).
struct RunStats {
  bool complete = false;
  double safety_min = 1.0;
  std::int64_t obstacle_contact_steps = 0;
  std::int64_t uav_pair_contacts = 0;            ///< sum over steps of touching UAV pairs
  std::int64_t uav_pair_contacts_after_1s = 0;   ///< the same after the initial transient
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();  ///< m, centre to surface
  double min_uav_distance = std::numeric_limits<double>::infinity();        ///< m, centre to centre
  double order_min = 1.0, order_mean = 0.0;
  /// Avoidance window: steps with some UAV within sensor range of an obstacle surface (ground truth).
  std::int64_t window_steps = 0;
  double window_order_min = 1.0, window_order_mean = 1.0;
  double final_tracking_error = 0.0;  ///< m
};

inline nlohmann::json to_json(const RunStats& r) {
  return {{"complete", r.complete},
          {"safety_min", r.safety_min},
          {"obstacle_contact_steps", r.obstacle_contact_steps},
          {"uav_pair_contacts", r.uav_pair_contacts},
          {"uav_pair_contacts_after_1s", r.uav_pair_contacts_after_1s},
          {"min_obstacle_clearance", r.min_obstacle_clearance},
          {"min_uav_distance", r.min_uav_distance},
          {"order_min", r.order_min},
          {"order_mean", r.order_mean},
          {"window_steps", r.window_steps},
          {"window_order_min", r.window_order_min},
          {"window_order_mean", r.window_order_mean},
          {"final_tracking_error", r.final_tracking_error}};
}

inline RunStats from_json(const nlohmann::json& j) {
  RunStats r;
  r.complete = j.at("complete");
  r.safety_min = j.at("safety_min");
  r.obstacle_contact_steps = j.at("obstacle_contact_steps");
  r.uav_pair_contacts = j.at("uav_pair_contacts");
  r.uav_pair_contacts_after_1s = j.at("uav_pair_contacts_after_1s");
  r.min_obstacle_clearance = j.at("min_obstacle_clearance");
  r.min_uav_distance = j.at("min_uav_distance");
  r.order_min = j.at("order_min");
  r.order_mean = j.at("order_mean");
  r.window_steps = j.at("window_steps");
  r.window_order_min = j.at("window_order_min");
  r.window_order_mean = j.at("window_order_mean");
  r.final_tracking_error = j.at("final_tracking_error");
  return r;
}

inline Scenario scenario_of(const RunSpec& s) {
  std::vector<std::string> o = {"seed=" + std::to_string(s.seed), "controller.type=" + s.controller,
                                "sensor.type=" + s.sensor};
  if (!s.profile.empty()) o.push_back("controller.profile=" + s.profile);
  return test::shipped_scenario(s.scenario, o);
}

inline RunStats simulate(const Scenario& scenario) {
  Simulation sim(scenario, 1);
  RunStats r;
  double order_sum = 0.0, window_sum = 0.0;
  std::int64_t samples = 0;
  auto observe = [&] {
    const Metrics& m = sim.metrics();
    r.safety_min = std::min(r.safety_min, m.safety);
    r.obstacle_contact_steps += m.obstacle_contacts > 0;
    r.uav_pair_contacts += m.uav_contacts;
    if (m.t > 1.0) r.uav_pair_contacts_after_1s += m.uav_contacts;
    r.min_obstacle_clearance = std::min(r.min_obstacle_clearance, m.min_obstacle_clearance);
    r.min_uav_distance = std::min(r.min_uav_distance, m.min_uav_distance);
    r.order_min = std::min(r.order_min, m.order);
    order_sum += m.order;
    ++samples;
    if (m.min_obstacle_clearance <= scenario.sensor.range) {
      ++r.window_steps;
      r.window_order_min = std::min(r.window_order_min, m.order);
      window_sum += m.order;
    }
    r.final_tracking_error = m.tracking_error;
  };
  observe();
  try {
    while (sim.step_index() < scenario.step_count()) {
      sim.step();
      observe();
    }
    r.complete = true;
  } catch (const SimulationFault&) {
    r.complete = false;
  }
  r.order_mean = order_sum / static_cast<double>(samples);
  r.window_order_mean = r.window_steps ? window_sum / static_cast<double>(r.window_steps) : 1.0;
  return r;
}

inline std::string cache_key(const Scenario& s) {
  // FNV-1a over the resolved scenario and the identity of this test binary.
  struct stat st {};
  std::string id = scenario_to_yaml(s);
  if (::stat("/proc/self/exe", &st) == 0) {
    for (long long v : {static_cast<long long>(st.st_mtime), static_cast<long long>(st.st_size),
                        static_cast<long long>(st.st_ino)}) {
      id += '|';
      id += std::to_string(v);
    }
  }
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

inline RunStats run_cached(const RunSpec& spec) {
  namespace fs = std::filesystem;
  const Scenario scenario = scenario_of(spec);
  const fs::path dir = fs::current_path() / "paper_cache";
  const fs::path file = dir / (spec.scenario + "-" + spec.controller + "-" + spec.profile + "-" + spec.sensor + "-" +
                               std::to_string(spec.seed) + "-" + cache_key(scenario) + ".json");
  if (fs::exists(file)) {
    try {
      return from_json(test::read_json(file));
    } catch (const std::exception&) {
      // A damaged entry is recomputed.
    }
  }
  const RunStats r = simulate(scenario);
  std::error_code ec;
  fs::create_directories(dir, ec);
  const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << to_json(r).dump(1);
  }
  fs::rename(tmp, file, ec);  // atomic: a concurrent test sees the whole entry or none
  return r;
}

/// Runs (or reads) every spec, two at a time (the project's 2-core budget).
inline std::vector<RunStats> run_all(const std::vector<RunSpec>& specs) {
  std::vector<RunStats> out(specs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next++) < specs.size();) out[i] = run_cached(specs[i]);
  };
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 2u);
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return out;
}

/// The five seeds of one configuration.
inline std::vector<RunStats> seeds_of(const std::string& scenario, const std::string& controller,
                                      const std::string& profile, const std::string& sensor) {
  std::vector<RunSpec> specs;
  for (int seed : kSeeds) specs.push_back({scenario, controller, profile, sensor, seed});
  return run_all(specs);
}

template <class F>
double mean_of(const std::vector<RunStats>& runs, F f) {
  double s = 0.0;
  for (const RunStats& r : runs) s += f(r);
  return s / static_cast<double>(runs.size());
}

}  // namespace starling::paper
