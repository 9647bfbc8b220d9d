#pragma once
// Frame-output options and glue shared by `starling run` (--frames ...) and
// `starling render` (docs/RENDERING.md). Everything here is a no-op when the
// executable is built without the renderer (STARLING_BUILD_RENDER=OFF).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "starling/record/run_scenario.hpp"
#include "starling/scenario/scenario.hpp"

namespace starling::cli {

/// What the user asked for on the command line.
struct FrameArgs {
  std::string dir;                ///< --frames DIR (run) / --out DIR (render)
  int every = 1;                  ///< --every N
  std::string size = "1280x720";  ///< --size WxH
  std::string camera = "chase";   ///< --camera chase|orbit|top|fixed:x,y,z
  std::string video;              ///< --video out.mp4
  int watch_uav = -1;             ///< --watch-uav N (run only)
};

/// Adds --every, --size, --camera and --video to a sub-command (the caller adds
/// the directory option, whose name differs between run and render).
void add_frame_options(CLI::App& command, FrameArgs& args);

/// Renders the frames of a live run through RunOptions::on_step.
class RunFrames {
 public:
  /// Checks the options before anything runs (InputError on a bad one).
  /// Inactive unless --frames or --video was given.
  RunFrames(const FrameArgs& args, const Scenario& scenario, const std::filesystem::path& out_dir, bool force,
            bool quiet);
  ~RunFrames();
  /// Sets options.on_step when active.
  void attach(RunOptions& options);
  /// After the run: waits for the encoder, reports, makes the video. Returns
  /// an exit code (kExitOk, or the code of a frame-writing failure).
  int finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace starling::cli
