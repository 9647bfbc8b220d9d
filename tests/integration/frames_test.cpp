// End-to-end frame output: `starling run --frames`, `starling render RUN_DIR`,
// --video with ffmpeg (checked by ffprobe) and without it, refusals, and that
// rendering never changes a run.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "support/test_support.hpp"

#ifdef STARLING_HAVE_RENDER
#include <stb/stb_image.h>
#endif

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;
using test::source_path;

#ifdef STARLING_HAVE_RENDER

std::string frame(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", i);
  return name;
}

int count_frames(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.path().filename().string().starts_with("frame_");
  return n;
}

/// Decodes a PNG file with stb_image; returns {width, height} or {0, 0}.
std::pair<int, int> decode(const std::filesystem::path& file) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(file.c_str(), &w, &h, &n, 3);
  if (!data) return {0, 0};
  stbi_image_free(data);
  return {w, h};
}

std::vector<std::string> run_args(const std::filesystem::path& out, std::vector<std::string> extra) {
  std::vector<std::string> a = {"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out", out.string(),
                                "--force", "--quiet", "--set", "duration=2"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

using Frames = test::RendererTest;  // skipped if the executable under test cannot render

TEST_F(Frames, TwoSecondRunWritesEveryNthStepAsDecodablePng) {
  const auto dir = scratch_dir();
  const auto r = run_cli(run_args(dir / "run", {"--frames", (dir / "frames").string(), "--every", "8", "--size",
                                                "320x180", "--watch-uav", "3"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // 2 s at dt = 0.025 is 80 steps; frames at steps 0, 8, ..., 80.
  EXPECT_EQ(count_frames(dir / "frames"), 11);
  for (int i = 0; i < 11; ++i) EXPECT_EQ(decode(dir / "frames" / frame(i)), std::make_pair(320, 180)) << frame(i);
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / frame(11)));
}

TEST_F(Frames, RenderingDoesNotChangeTheRun) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run_cli(run_args(dir / "plain", {})).exit_code, 0);
  const auto r = run_cli(run_args(dir / "drawn", {"--frames", (dir / "frames").string(), "--every", "5", "--size",
                                                  "160x90", "--watch-uav", "0", "--camera", "orbit"}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"trajectory.csv", "metrics.csv", "obstacles.csv", "leader.csv"})
    EXPECT_EQ(read_text(dir / "plain" / f), read_text(dir / "drawn" / f)) << f;
}

TEST_F(Frames, RenderCommandDrawsARecordedRun) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run_cli(run_args(dir / "run", {"--set", "swarm.count=6"})).exit_code, 0);
  // 21 recorded samples (every 4th of 80 steps, plus t = 0); every 2nd -> 11 frames.
  const auto r = run_cli({"render", (dir / "run").string(), "--every", "2", "--size", "160x90", "--camera", "top"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_frames(dir / "run" / "frames"), 11);
  EXPECT_EQ(decode(dir / "run" / "frames" / frame(10)), std::make_pair(160, 90));
  // The same files render to the same bytes.
  const auto again = run_cli({"render", (dir / "run").string(), "--out", (dir / "again").string(), "--every", "2",
                              "--size", "160x90", "--camera", "top"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  for (int i = 0; i < 11; ++i)
    EXPECT_EQ(read_text(dir / "run" / "frames" / frame(i)), read_text(dir / "again" / frame(i))) << frame(i);
}

TEST_F(Frames, RenderRefusesADirectoryThatIsNotARun) {
  const auto dir = scratch_dir();
  const auto r = run_cli({"render", dir.string()});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  // The same message as `plot`: both open run directories through report::open_run_dir.
  EXPECT_NE(r.output.find("summary.json: cannot read (is this a run directory"), std::string::npos) << r.output;
}

TEST_F(Frames, BadFrameOptionsAreRefusedBeforeTheRun) {
  const auto dir = scratch_dir();
  auto r = run_cli(run_args(dir / "a", {"--frames", (dir / "f").string(), "--camera", "sideways"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--camera sideways"), std::string::npos) << r.output;
  r = run_cli(run_args(dir / "b", {"--frames", (dir / "f").string(), "--size", "1280by720"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--size 1280by720"), std::string::npos) << r.output;
  r = run_cli(run_args(dir / "c", {"--frames", (dir / "f").string(), "--watch-uav", "50"}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--watch-uav 50"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "a"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f"));
}

TEST_F(Frames, ExistingFramesNeedForceAndAreThenReplaced) {
  const auto dir = scratch_dir();
  std::filesystem::create_directories(dir / "f");
  std::ofstream(dir / "f" / frame(99)) << "stale";
  const std::vector<std::string> frames = {"--frames", (dir / "f").string(), "--every", "40", "--size", "64x64"};
  std::vector<std::string> args = {"run", source_path("scenarios/dynamic_threat.yaml").string(), "--out",
                                   (dir / "run").string(), "--quiet", "--set", "duration=2"};
  args.insert(args.end(), frames.begin(), frames.end());
  auto r = run_cli(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("already holds frames"), std::string::npos) << r.output;
  args.push_back("--force");
  r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(count_frames(dir / "f"), 3);  // steps 0, 40, 80; the stale frame is gone
}

TEST_F(Frames, VideoNeedsFfmpegAndOtherwiseKeepsTheFrames) {
  const auto dir = scratch_dir();
  // An empty PATH hides any installed ffmpeg.
  const std::string exe = test::starling_exe();
  const std::string cmd = "PATH=/nonexistent '" + exe + "' run '" +
                          source_path("scenarios/dynamic_threat.yaml").string() + "' --out '" + (dir / "run").string() +
                          "' --quiet --set duration=1 --every 20 --size 64x64 --video '" + (dir / "v.mp4").string() +
                          "' 2>&1";
  std::string output;
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) output.append(buf, n);
  const int status = pclose(p);
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find("ffmpeg is not installed"), std::string::npos) << output;
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  EXPECT_EQ(count_frames(dir / "run" / "frames"), 3);  // --video alone keeps its frames beside the records
}

/// Runs a shell command; its standard output.
std::string shell_output(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[512];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  pclose(p);
  return out;
}

TEST_F(Frames, VideoIsAnH264Mp4OfEveryFrameAtTheFrameSize) {
  if (std::system("command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null") != 0) {
    // scripts/setup installs ffmpeg: in CI its absence is a failure, elsewhere a skip.
    if (std::getenv("CI")) FAIL() << "ffmpeg/ffprobe not installed (scripts/setup installs them)";
    GTEST_SKIP() << "ffmpeg/ffprobe not installed (scripts/setup installs them)";
  }
  const auto dir = scratch_dir();
  const auto video = dir / "v.mp4";
  // 2 s at dt = 0.025 is 80 steps; frames at steps 0, 10, ..., 80.
  const auto r = run_cli(run_args(dir / "run", {"--frames", (dir / "frames").string(), "--every", "10", "--size",
                                                "96x64", "--video", video.string()}));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(std::filesystem::exists(video)) << r.output;
  const std::string probe = shell_output(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=codec_name,width,height,nb_read_frames "
      "-of default=noprint_wrappers=1 '" + video.string() + "'");
  EXPECT_NE(probe.find("codec_name=h264\n"), std::string::npos) << probe;
  EXPECT_NE(probe.find("width=96\n"), std::string::npos) << probe;
  EXPECT_NE(probe.find("height=64\n"), std::string::npos) << probe;
  EXPECT_NE(probe.find("nb_read_frames=9\n"), std::string::npos) << probe;
}

#else

TEST(Frames, BuiltWithoutTheRenderer) { GTEST_SKIP() << "STARLING_BUILD_RENDER=OFF"; }

#endif

}  // namespace
}  // namespace starling
