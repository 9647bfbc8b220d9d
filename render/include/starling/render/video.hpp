#pragma once
// Assembling a frame sequence into a video with ffmpeg, when it is installed.

#include <filesystem>
#include <string>

namespace starling::render {

/// The executable `name` found on $PATH, or an empty path.
std::filesystem::path find_on_path(const std::string& name);

struct VideoResult {
  bool written = false;
  std::string message;  ///< what happened, for the user (also when ffmpeg is missing)
};

/// Encodes dir/frame_%06d.png at `fps` frames per second into `out` as H.264
/// with yuv420p pixels (plays everywhere; odd sizes are padded to even). Never
/// throws for a missing ffmpeg or a failed encode: the frames are kept and the
/// message says why there is no video.
VideoResult assemble_video(const std::filesystem::path& frames_dir, const std::filesystem::path& out, double fps);

}  // namespace starling::render
