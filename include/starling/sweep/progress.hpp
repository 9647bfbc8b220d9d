#pragma once
// The sweep's progress bar on stderr: runs done of total, failures, rate and
// time remaining, on the shared ProgressLine (at most 4 times a second on a
// terminal).

#include <cstddef>
#include <string>

#include "starling/common/progress_line.hpp"

namespace starling::sweep {

class SweepProgress {
 public:
  /// `resumed` runs were already done before this start (not counted in the rate).
  SweepProgress(std::size_t total, std::size_t resumed, bool quiet);
  /// After each finished run: `done` includes the resumed ones.
  void update(std::size_t done, std::size_t failed);
  /// The last line (always printed unless quiet).
  void finish(std::size_t done, std::size_t failed);

 private:
  void print(std::size_t done, std::size_t failed, bool final);
  std::size_t total_, resumed_;
  ProgressLine line_;
};

/// "1:02:03" / "4:05" for a number of seconds.
std::string format_duration(double seconds);

}  // namespace starling::sweep
