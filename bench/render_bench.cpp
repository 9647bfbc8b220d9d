// Rendering throughput for the 50-UAV paper scene (scenarios/obstacle_dense.yaml)
// at 1280x720, 2x supersampled, chase camera, with trails and one UAV's ray fan:
//
//   RenderFrame     GL pass + downsample + overlay (the simulation thread's share)
//   EncodePng       PNG encoding of one frame (the worker thread's share)
//   FramesEndToEnd  FrameSequence::add as `starling run --frames` uses it: render,
//                   queue, encode on the worker, write the file; items/s = frames/s
//
// "Time" is wall-clock; "CPU" is the whole process's CPU time (llvmpipe's
// rasteriser threads and the PNG worker included), so 2 cores / CPU bounds
// the frame rate an otherwise idle 2-core machine can reach.
//
// Run: build-render/bench/starling_render_bench --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <filesystem>

#include "starling/render/frame_sequence.hpp"
#include "starling/render/snapshot_from_simulation.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::render {
namespace {

constexpr int kWidth = 1280, kHeight = 720;
constexpr std::int64_t kWarmupSteps = 400;  // 10 s in: the swarm is among the obstacles

/// The paper scene 10 s in, with 3 s trails and UAV 0's ray fan.
const SceneSnapshot& paper_scene() {
  static const SceneSnapshot scene = [] {
    const Scenario scenario = load_scenario(std::string(STARLING_SOURCE_DIR) + "/scenarios/obstacle_dense.yaml");
    Simulation sim(scenario, 0);
    sim.watch_rays(0);
    TrailHistory trails;
    for (std::int64_t k = 0; k < kWarmupSteps; ++k) {
      trails.add(sim.time(), snapshot_from_simulation(sim).uavs);
      sim.step();
    }
    SceneSnapshot s = snapshot_from_simulation(sim, 0);
    trails.add(s.t, s.uavs);
    trails.copy_to(s.trails);
    return s;
  }();
  return scene;
}

RenderConfig config() {
  RenderConfig c;
  c.width = kWidth;
  c.height = kHeight;
  return c;
}

void RenderFrame(benchmark::State& state) {
  const SceneSnapshot& scene = paper_scene();
  Renderer renderer(config());
  const CameraView view = frame_camera(CameraSpec{}, scene, kWidth, kHeight);
  Image image;
  for (auto _ : state) {
    renderer.render(scene, view, image);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(RenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void EncodePng(benchmark::State& state) {
  const SceneSnapshot& scene = paper_scene();
  Renderer renderer(config());
  const Image image = renderer.render(scene, frame_camera(CameraSpec{}, scene, kWidth, kHeight));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const auto png = encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(EncodePng)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

void FramesEndToEnd(benchmark::State& state) {
  const SceneSnapshot& scene = paper_scene();
  const auto dir = std::filesystem::temp_directory_path() / "starling-render-bench";
  std::filesystem::remove_all(dir);
  FrameOptions options;
  options.dir = dir;
  options.render = config();
  options.force = true;
  {
    FrameSequence frames(options);
    for (auto _ : state) frames.add(scene);
    frames.finish();  // the last frames' encoding counts too
  }
  state.SetItemsProcessed(state.iterations());
  std::filesystem::remove_all(dir);
}
BENCHMARK(FramesEndToEnd)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(3.0);

}  // namespace
}  // namespace starling::render

BENCHMARK_MAIN();
