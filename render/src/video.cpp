#include "starling/render/video.hpp"

#include <cstdio>
#include <cstdlib>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace starling::render {

std::filesystem::path find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string dirs = path;
  std::size_t start = 0;
  for (;;) {
    const auto colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon - start);
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && std::filesystem::is_regular_file(candidate)) return candidate;
    if (colon == std::string::npos) return {};
    start = colon + 1;
  }
}

VideoResult assemble_video(const std::filesystem::path& frames_dir, const std::filesystem::path& out, double fps) {
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g", fps);
  const std::string pattern = (frames_dir / "frame_%06d.png").string();
  const std::string by_hand = "ffmpeg -framerate " + std::string(rate) + " -i " + pattern +
                              " -c:v libx264 -pix_fmt yuv420p " + out.string();
  const std::filesystem::path ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty())
    return {false, "ffmpeg is not installed (not found on PATH): no video written; the PNG frames are kept in " +
                       frames_dir.string() + " (assemble them later with: " + by_hand + ")"};

  std::vector<std::string> args = {"ffmpeg", "-y", "-hide_banner", "-loglevel", "error", "-framerate", rate,
                                   "-i", pattern, "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-movflags", "+faststart", out.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, ffmpeg.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    return {false, "could not start " + ffmpeg.string() + ": no video written; the PNG frames are kept in " +
                       frames_dir.string()};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return {false, "ffmpeg failed (see its message above): no video written; the PNG frames are kept in " +
                       frames_dir.string()};
  return {true, "video written to " + out.string()};
}

}  // namespace starling::render
