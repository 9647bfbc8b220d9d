#pragma once
// Runs behind the paper tests (tests/paper/): each comparison (starling and
// the Olfati-Saber baseline on one shipped scenario over kSeeds) is one
// `starling sweep` run through the sweep engine with its runs kept, and each
// kept run is read back as `starling compare` reads it (load_run, run_stats),
// so the claims are judged on the same numbers by the same code. ctest runs
// every test in its own process: the sweeps live on disk (the test's working
// directory, paper_cache/), in a folder named by the comparison and the
// identity of this test binary, so the claims of one scenario share one sweep
// and a rebuilt binary never reuses a stale run (a changed scenario file gives
// new run fingerprints: the sweep's resume runs it again).

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "starling/report/run_data.hpp"
#include "starling/report/run_stats.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "starling/sweep/sweep.hpp"
#include "support/test_support.hpp"

namespace starling::paper {

inline const std::vector<int> kSeeds = {1, 2, 3, 4, 5};

/// Each controller's runs of one comparison, in seed order.
struct Comparison {
  std::vector<report::RunStats> starling, baseline;
};

/// Runs (or resumes) the sweep of `scenario` with controllers starling and olfati_saber over
/// `seeds` and the fixed overrides `set` in `dir`, two jobs (the project's 2-core budget), runs
/// kept, and reads every run back.
inline Comparison sweep_comparison(const std::filesystem::path& dir, const std::string& scenario,
                                   const std::vector<std::pair<std::string, std::string>>& set,
                                   const std::vector<int>& seeds) {
  std::filesystem::create_directories(dir);
  const auto file = dir / "sweep.yaml";
  {
    std::ofstream out(file);
    out << "base: " << test::source_path("scenarios/" + scenario + ".yaml").string() << "\n"
        << "controllers: [starling, olfati_saber]\nseeds: [";
    for (std::size_t k = 0; k < seeds.size(); ++k) out << (k ? ", " : "") << seeds[k];
    out << "]\nset: {";
    for (std::size_t k = 0; k < set.size(); ++k) out << (k ? ", " : "") << set[k].first << ": " << set[k].second;
    out << "}\n";
  }
  sweep::SweepOptions o;
  o.sweep_file = file.string();
  o.out_dir = dir / "sweep";
  o.jobs = 2;
  o.keep_runs = true;
  o.plots = false;
  o.quiet = true;
  const sweep::SweepOutcome outcome = sweep::run_sweep(o);
  EXPECT_EQ(outcome.done, outcome.runs) << outcome.lost_message;
  const test::Csv runs = test::read_csv(o.out_dir / "runs.csv");
  const int controller = runs.column("controller"), id = runs.column("run_id");
  Comparison c;
  for (const auto& row : runs.rows) {
    report::RunStats stats = report::run_stats(report::load_run(o.out_dir / "runs" / row[static_cast<std::size_t>(id)]));
    (row[static_cast<std::size_t>(controller)] == "starling" ? c.starling : c.baseline).push_back(std::move(stats));
  }
  return c;
}

/// A name for this test binary's build: a rebuilt binary gets a new one.
inline std::string binary_identity() {
  struct stat st {};
  if (::stat("/proc/self/exe", &st) != 0) return "unknown";
  return std::to_string(static_cast<long long>(st.st_mtime)) + "-" + std::to_string(static_cast<long long>(st.st_size)) +
         "-" + std::to_string(static_cast<long long>(st.st_ino));
}

/// The comparison on a shipped scenario, starling with `profile`, both with `sensor`, over
/// kSeeds. The statistics are kept beside the sweep (stats.json) and the kept runs' large
/// series removed, so later test processes read the numbers without the files.
inline Comparison comparison(const std::string& scenario, const std::string& profile, const std::string& sensor) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::current_path() / "paper_cache" / (scenario + "-" + profile + "-" + sensor + "-" + binary_identity());
  const fs::path cached = dir / "stats.json";
  if (fs::exists(cached)) {
    try {
      const auto j = nlohmann::ordered_json::parse(test::read_text(cached));
      Comparison c;
      for (const auto& r : j.at("starling")) c.starling.push_back(report::run_stats_from_json(r));
      for (const auto& r : j.at("baseline")) c.baseline.push_back(report::run_stats_from_json(r));
      return c;
    } catch (const std::exception&) {
      // A damaged entry is recomputed from scratch (its kept runs are gone).
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  const Comparison c =
      sweep_comparison(dir, scenario, {{"sensor.type", sensor}, {"controller.profile", profile}}, kSeeds);
  nlohmann::ordered_json j;
  for (const auto& r : c.starling) j["starling"].push_back(report::to_json(r));
  for (const auto& r : c.baseline) j["baseline"].push_back(report::to_json(r));
  const fs::path tmp = cached.string() + ".tmp" + std::to_string(::getpid());
  std::ofstream(tmp) << j.dump(1);
  std::error_code ec;
  fs::rename(tmp, cached, ec);  // atomic: a concurrent test sees the whole entry or none
  fs::remove_all(dir / "sweep" / "runs", ec);
  return c;
}

}  // namespace starling::paper
