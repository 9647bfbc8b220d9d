#pragma once
// One progress line on stderr, shared by `starling run` and `starling sweep`:
// on a terminal one line rewritten in place at the caller's pace, otherwise
// (logs, CI) a plain line at most every 10 s, so logs stay readable. The
// callers say what the line reads; this decides when and how it is written.

#include <chrono>
#include <string>

namespace starling {

class ProgressLine {
 public:
  /// On a terminal: the first line after `tty_first` s, then at most every `tty_every` s.
  ProgressLine(bool quiet, double tty_first, double tty_every);
  /// True if a line is due now (never when quiet); the caller then print()s one.
  bool due();
  /// Writes `text` (rewriting the previous line on a terminal); `final` ends the line.
  void print(const std::string& text, bool final);
  bool quiet() const { return quiet_; }
  bool shown() const { return shown_; }
  /// s since construction.
  double elapsed() const;

 private:
  using Clock = std::chrono::steady_clock;
  bool quiet_, tty_;
  double tty_first_, tty_every_;
  Clock::time_point start_, last_;
  bool shown_ = false;
};

}  // namespace starling
