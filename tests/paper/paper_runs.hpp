#pragma once
// Runs behind the paper-claims tests (tests/paper/claims_test.cpp): shipped
// scenarios recorded and read back as `starling compare` does, reduced to the
// comparison statistics (report::RunStats). ctest runs every test in its own
// process, so the numbers of each run are cached on disk (the test's working
// directory, paper_cache/), keyed by the resolved scenario and the test
// binary, so that the five claims share one set of simulations. A rebuilt binary or a changed
// scenario gives new keys, so a stale result is never reused.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "starling/common/work_pool.hpp"
#include "starling/report/run_data.hpp"
#include "starling/report/run_stats.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sim/run_scenario.hpp"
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

inline Scenario scenario_of(const RunSpec& s) {
  std::vector<std::string> o = {"seed=" + std::to_string(s.seed), "controller.type=" + s.controller,
                                "sensor.type=" + s.sensor};
  if (!s.profile.empty()) o.push_back("controller.profile=" + s.profile);
  return test::shipped_scenario(s.scenario, o);
}

/// Records the run into `dir` and reads it back as `starling compare` does
/// (load_run, run_stats): the claims are judged on the same numbers.
inline report::RunStats simulate(const Scenario& scenario, const std::filesystem::path& dir) {
  RunOptions o;
  o.out_dir = dir;
  o.force = true;
  o.quiet = true;
  o.threads = 1;
  std::filesystem::create_directories(dir);
  run_scenario(scenario, o);
  report::RunStats stats = report::run_stats(report::load_run(dir));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);  // the series are large; the statistics are cached
  return stats;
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

inline report::RunStats run_cached(const RunSpec& spec) {
  namespace fs = std::filesystem;
  const Scenario scenario = scenario_of(spec);
  const fs::path dir = fs::current_path() / "paper_cache";
  const std::string name = spec.scenario + "-" + spec.controller + "-" + spec.profile + "-" + spec.sensor + "-" +
                           std::to_string(spec.seed) + "-" + cache_key(scenario);
  const fs::path file = dir / (name + ".json");
  if (fs::exists(file)) {
    try {
      return report::run_stats_from_json(nlohmann::ordered_json::parse(test::read_text(file)));
    } catch (const std::exception&) {
      // A damaged entry is recomputed.
    }
  }
  const report::RunStats r = simulate(scenario, dir / (name + ".run"));
  const fs::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << report::to_json(r).dump(1);
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);  // atomic: a concurrent test sees the whole entry or none
  return r;
}

/// Runs (or reads) every spec, two at a time (the project's 2-core budget).
inline std::vector<report::RunStats> run_all(const std::vector<RunSpec>& specs) {
  std::vector<report::RunStats> out(specs.size());
  const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 2u));
  run_jobs(specs.size(), threads, [&](std::size_t k) { out[k] = run_cached(specs[k]); });
  return out;
}

}  // namespace starling::paper
