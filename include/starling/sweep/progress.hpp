#pragma once
// The sweep's progress bar on stderr: runs done of total, failures, rate and
// time remaining. On a terminal one line rewritten at most 4 times a second;
// otherwise (logs, CI) a plain line at most every 10 s.

#include <chrono>
#include <cstddef>
#include <string>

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
  using Clock = std::chrono::steady_clock;
  std::size_t total_, resumed_;
  bool quiet_, tty_;
  Clock::time_point start_, last_;
  bool shown_ = false;
};

/// "1:02:03" / "4:05" for a number of seconds.
std::string format_duration(double seconds);

}  // namespace starling::sweep
