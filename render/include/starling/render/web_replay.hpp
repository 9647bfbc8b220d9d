#pragma once
// The data of `starling view` (docs/RENDERING.md, "Interactive replay in the
// browser"): a run directory read back through RecordedRun and packed into one
// JSON document for the page's script. Bulky per-sample arrays are quantised
// typed arrays in base64; samples are thinned to every N-th recorded one.

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "starling/render/renderer.hpp"

namespace starling::render {

/// UAV-samples (UAVs x kept samples) the automatic decimation aims at: about
/// 17 bytes each in the page, so the data stays under ~20 MB whatever the swarm.
inline constexpr long long kUavSampleBudget = 1'000'000;
/// The metric plots keep at most this many points (every k-th metrics row).
inline constexpr std::size_t kMaxPlotPoints = 4000;

struct WebReplayOptions {
  int every = 0;  ///< keep every N-th recorded sample (the first at t = 0); 0 = automatic_every()
  std::filesystem::path uav_mesh = default_uav_mesh_path();
};

struct WebReplayData {
  nlohmann::json json;            ///< what the page reads (layout in web_replay.cpp)
  int every = 1;                  ///< decimation used
  std::size_t samples = 0;        ///< samples kept
  std::size_t recorded = 0;       ///< samples in the run
};

/// The smallest N that keeps uav_count x ceil(samples / N) within kUavSampleBudget.
int automatic_every(long long uav_count, long long samples);

/// Reads the run directory. Throws InputError `file:line: ...` (from the run's
/// readers) on a missing file, a bad row or files that disagree.
WebReplayData encode_web_replay(const std::filesystem::path& run_dir, const WebReplayOptions& options);

/// Base64 (RFC 4648 alphabet, padded) of raw bytes.
std::string base64(const void* data, std::size_t bytes);

}  // namespace starling::render
