// `starling render RUN_DIR [--out DIR] [--every N] [--size WxH] [--camera C] [--video F] [--force]`:
// frames of a recorded run, from the files `starling run` wrote (docs/RENDERING.md).

#include <iostream>

#include "cli/commands.hpp"
#include "cli/frame_output.hpp"
#include "starling/common/errors.hpp"

#ifdef STARLING_HAVE_RENDER
#include "starling/render/frame_sequence.hpp"
#include "starling/render/recorded_run.hpp"
#include "starling/render/video.hpp"
#endif

namespace starling::cli {

namespace {

struct RenderArgs {
  std::string run_dir;
  FrameArgs frames;
  bool force = false;
  bool quiet = false;
} g_render;

int render_command() {
#ifdef STARLING_HAVE_RENDER
  const std::filesystem::path run_dir = g_render.run_dir;
  render::RecordedRun run(run_dir);
  const Scenario& scenario = run.scenario();

  render::FrameOptions o;
  o.dir = g_render.frames.dir.empty() ? run_dir / "frames" : std::filesystem::path(g_render.frames.dir);
  o.every = g_render.frames.every;
  std::tie(o.render.width, o.render.height) = render::parse_size(g_render.frames.size);
  o.camera = render::CameraSpec::parse(g_render.frames.camera);
  o.force = g_render.force;
  render::check_frames_dir(o.dir, o.force);
  render::FrameSequence frames(o);

  // Trails are sampled at the recorded period, so they match a live run's.
  const double sample_period = scenario.record_every * scenario.dt;
  render::TrailHistory trails(o.trail_seconds, sample_period);
  render::SceneSnapshot scene;
  for (long long k = 0; run.next(scene); ++k) {
    trails.add(scene.t, scene.uavs);
    if (k % o.every != 0) continue;
    trails.copy_to(scene.trails);
    frames.add(scene);
  }
  const int count = frames.finish();
  if (!g_render.quiet) std::cerr << count << " frames in " << o.dir.string() << "\n";
  if (!g_render.frames.video.empty()) {
    const render::VideoResult v =
        render::assemble_video(o.dir, g_render.frames.video, 1.0 / (o.every * sample_period));
    if (!v.written || !g_render.quiet) std::cerr << (v.written ? "" : "warning: ") << v.message << "\n";
  }
  return kExitOk;
#else
  throw InputError("this starling was built without the renderer (STARLING_BUILD_RENDER=OFF)");
#endif
}

}  // namespace

void add_render_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("render", "Render PNG frames (and a video) of a recorded run directory");
  cmd->add_option("run_dir", g_render.run_dir, "Directory written by `starling run`")->required();
  cmd->add_option("--out,-o", g_render.frames.dir, "Frames directory (default: RUN_DIR/frames)");
  add_frame_options(*cmd, g_render.frames);
  cmd->add_flag("--force,-f", g_render.force, "Replace frames already in the frames directory");
  cmd->add_flag("--quiet,-q", g_render.quiet, "No summary line");
  cmd->callback([] { set_exit_code(render_command()); });
}

}  // namespace starling::cli
