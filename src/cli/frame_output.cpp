#include "cli/frame_output.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "starling/common/errors.hpp"

#ifdef STARLING_HAVE_RENDER
#include "starling/render/frame_sequence.hpp"
#include "starling/render/video.hpp"
#endif

namespace starling::cli {

void add_frame_options(CLI::App& command, FrameArgs& args) {
#ifdef STARLING_HAVE_RENDER
  command.add_option("--every", args.every, "Write a frame every N steps (run) or recorded samples (render)")
      ->check(CLI::PositiveNumber);
  command.add_option("--size", args.size, "Frame size WIDTHxHEIGHT in pixels (default 1280x720)");
  command.add_option("--camera", args.camera, "chase (default), orbit, top or fixed:x,y,z (metres)");
  command.add_option("--video", args.video, "Also assemble the frames into this H.264 MP4 (needs ffmpeg)");
#else
  (void)command;
  (void)args;
#endif
}

#ifdef STARLING_HAVE_RENDER

struct RunFrames::Impl {
  render::FrameOptions options;
  std::string video;
  double fps = 0.0;
  bool quiet = false;
  std::unique_ptr<render::SimulationFrames> frames;
  std::string error;  // first failure while rendering; the run itself goes on
  int error_code = kExitOk;
};

RunFrames::RunFrames(const FrameArgs& args, const Scenario& scenario, const std::filesystem::path& out_dir,
                     bool force, bool quiet) {
  if (args.dir.empty() && args.video.empty()) return;
  auto impl = std::make_unique<Impl>();
  render::FrameOptions& o = impl->options;
  // --video alone still needs the frames somewhere: beside the run's records.
  o.dir = args.dir.empty() ? out_dir / "frames" : std::filesystem::path(args.dir);
  o.every = args.every;
  std::tie(o.render.width, o.render.height) = render::parse_size(args.size);
  o.camera = render::CameraSpec::parse(args.camera);
  o.force = force;
  if (args.watch_uav >= scenario.swarm.count)
    throw InputError("--watch-uav " + std::to_string(args.watch_uav) + ": the swarm has UAVs 0.." +
                     std::to_string(scenario.swarm.count - 1));
  o.watch_uav = args.watch_uav;
  render::check_frames_dir(o.dir, force);
  impl->video = args.video;
  impl->fps = 1.0 / (args.every * scenario.dt);  // the video plays in real time
  impl->quiet = quiet;
  impl->frames = std::make_unique<render::SimulationFrames>(o);  // loads the assets now: bad ones fail early
  impl_ = std::move(impl);
}

RunFrames::~RunFrames() = default;

void RunFrames::attach(RunOptions& options) {
  if (!impl_) return;
  Impl* impl = impl_.get();
  // Watching a UAV's rays only keeps a copy of its fan; results never change.
  options.watch_uav = impl->options.watch_uav;
  options.on_step = [impl](const Simulation& sim) {
    if (!impl->error.empty()) return;
    try {
      impl->frames->observe(sim);
    } catch (const InputError& e) {
      impl->error = e.what();
      impl->error_code = kExitBadInput;
    } catch (const std::exception& e) {
      impl->error = e.what();
      impl->error_code = kExitInternal;
    }
  };
}

int RunFrames::finish() {
  if (!impl_) return kExitOk;
  Impl& impl = *impl_;
  int frames = 0;
  if (impl.error.empty()) {
    try {
      frames = impl.frames->finish();
    } catch (const std::exception& e) {
      impl.error = e.what();
      impl.error_code = kExitInternal;
    }
  }
  if (!impl.error.empty()) {
    std::cerr << "error: frames: " << impl.error << " (the run's records are complete)\n";
    return impl.error_code;
  }
  if (!impl.quiet) std::cerr << frames << " frames in " << impl.options.dir.string() << "\n";
  if (!impl.video.empty()) {
    const render::VideoResult v = render::assemble_video(impl.options.dir, impl.video, impl.fps);
    if (!v.written || !impl.quiet) std::cerr << (v.written ? "" : "warning: ") << v.message << "\n";
  }
  return kExitOk;
}

#else  // built without the renderer

struct RunFrames::Impl {};
RunFrames::RunFrames(const FrameArgs&, const Scenario&, const std::filesystem::path&, bool, bool) {}
RunFrames::~RunFrames() = default;
void RunFrames::attach(RunOptions&) {}
int RunFrames::finish() { return kExitOk; }

#endif

}  // namespace starling::cli
