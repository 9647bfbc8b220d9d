#include "starling/render/frame_sequence.hpp"

#include <charconv>
#include <cstdio>

#include "starling/common/errors.hpp"
#include "starling/render/snapshot_from_simulation.hpp"

namespace starling::render {

namespace {

bool is_frame_file(const std::filesystem::path& p) {
  const std::string name = p.filename().string();
  return name.starts_with("frame_") && p.extension() == ".png";
}

}  // namespace

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find('x');
  int w = 0, h = 0;
  auto number = [](const std::string& s, int& v) {
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return !s.empty() && ec == std::errc() && ptr == s.data() + s.size();
  };
  if (x == std::string::npos || !number(text.substr(0, x), w) || !number(text.substr(x + 1), h))
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 1280x720");
  if (w < 16 || h < 16 || w > kMaxImageSide || h > kMaxImageSide)
    throw InputError("--size " + text + ": each side must be 16.." + std::to_string(kMaxImageSide) + " px");
  return {w, h};
}

void check_frames_dir(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": exists and is not a directory");
  if (force) return;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (is_frame_file(entry.path()))
      throw InputError(dir.string() + ": already holds frames (" + entry.path().filename().string() +
                       "); pass --force to replace them, or choose another directory");
}

std::string frame_file_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", index);
  return name;
}

FrameSequence::FrameSequence(const FrameOptions& options)
    : options_(options), renderer_(options.render), writer_(options.queue) {
  if (options_.every < 1) throw InputError("--every " + std::to_string(options_.every) + ": must be at least 1");
}

void FrameSequence::open_dir() {
  namespace fs = std::filesystem;
  check_frames_dir(options_.dir, options_.force);
  std::error_code ec;
  fs::create_directories(options_.dir, ec);
  if (ec) throw InputError(options_.dir.string() + ": cannot create the frames directory: " + ec.message());
  // With --force, stale frames of an earlier, longer sequence must not follow ours.
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(options_.dir, ec))
    if (is_frame_file(entry.path())) stale.push_back(entry.path());
  for (const auto& p : stale) fs::remove(p, ec);
}

void FrameSequence::add(const SceneSnapshot& scene) {
  if (count_ == 0) open_dir();
  const RenderConfig& c = renderer_.config();
  const CameraView view = frame_camera(options_.camera, scene, c.width, c.height);
  Image image = renderer_.render(scene, view);
  writer_.submit(options_.dir / frame_file_name(count_), std::move(image));
  ++count_;
}

int FrameSequence::finish() {
  writer_.finish();
  return count_;
}

SimulationFrames::SimulationFrames(const FrameOptions& options) : frames_(options), trails_(options.trail_seconds) {}

void SimulationFrames::observe(const Simulation& sim) {
  const bool frame_due = sim.step_index() % frames_.options().every == 0;
  SceneSnapshot scene = snapshot_from_simulation(sim, frame_due ? frames_.options().watch_uav : -1);
  trails_.add(scene.t, scene.uavs);
  if (!frame_due) return;
  trails_.copy_to(scene.trails);
  frames_.add(scene);
}

}  // namespace starling::render
