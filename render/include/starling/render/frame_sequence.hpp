#pragma once
// Numbered PNG frame sequences: DIR/frame_000000.png, frame_000001.png, ...
// (consecutive, whatever --every is). FrameSequence renders snapshots on the
// calling thread and hands the images to a PngWriter; SimulationFrames is the
// per-step hook of a live run (RunOptions::on_step) built on it.

#include <filesystem>
#include <memory>
#include <string>

#include "starling/render/camera.hpp"
#include "starling/render/png_writer.hpp"
#include "starling/render/renderer.hpp"
#include "starling/render/trail_history.hpp"
#include "starling/sim/simulation.hpp"

namespace starling::render {

struct FrameOptions {
  std::filesystem::path dir;  ///< where the frames go (created at the first frame)
  int every = 1;              ///< a frame every N steps (live) or N recorded samples (render)
  RenderConfig render;        ///< size, supersampling, assets
  CameraSpec camera;
  int watch_uav = -1;         ///< UAV whose ray fan is drawn (live runs), -1 for none
  bool force = false;         ///< replace frames already in dir
  std::size_t queue = 4;      ///< frames waiting for the encoder before rendering blocks
  double trail_seconds = 3.0; ///< s of simulated time each trail shows
};

/// "1280x720" -> {1280, 720}. Throws InputError for anything else.
std::pair<int, int> parse_size(const std::string& text);

/// Refuses, before anything runs, a dir that is not a directory or that
/// already holds frame_*.png files (unless force, in which case they are
/// deleted when the first frame is written). Creates nothing.
void check_frames_dir(const std::filesystem::path& dir, bool force);

/// "frame_000042.png"
std::string frame_file_name(int index);

class FrameSequence {
 public:
  /// Builds the renderer (loads the assets). Throws InputError on bad assets or size.
  explicit FrameSequence(const FrameOptions& options);
  /// Renders the snapshot with the options' camera and queues it as the next frame.
  void add(const SceneSnapshot& scene);
  /// Waits for every frame to be written; returns how many were. Rethrows a write failure.
  int finish();
  int count() const { return count_; }
  const FrameOptions& options() const { return options_; }

 private:
  void open_dir();
  FrameOptions options_;
  Renderer renderer_;
  PngWriter writer_;
  int count_ = 0;
};

/// Feeds a live run: call after the initial state and after every step (it
/// reads the simulation only). Keeps the trails at every call, renders every
/// `every`-th step.
class SimulationFrames {
 public:
  explicit SimulationFrames(const FrameOptions& options);
  void observe(const Simulation& sim);
  int finish() { return frames_.finish(); }
  int count() const { return frames_.count(); }

 private:
  FrameSequence frames_;
  TrailHistory trails_;
};

}  // namespace starling::render
