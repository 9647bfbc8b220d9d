#include "starling/common/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace starling {

namespace {
constexpr double kLogEvery = 10.0;  ///< s between lines when stderr is not a terminal
}

ProgressLine::ProgressLine(bool quiet, double tty_first, double tty_every)
    : quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1), tty_first_(tty_first), tty_every_(tty_every),
      start_(Clock::now()), last_(start_) {}

double ProgressLine::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

bool ProgressLine::due() {
  if (quiet_) return false;
  const auto now = Clock::now();
  const double wait = shown_ ? (tty_ ? tty_every_ : kLogEvery) : (tty_ ? tty_first_ : kLogEvery);
  if (std::chrono::duration<double>(now - last_).count() < wait) return false;
  last_ = now;
  return true;
}

void ProgressLine::print(const std::string& text, bool final) {
  if (quiet_) return;
  shown_ = true;
  // The trailing blanks cover the end of a longer previous line.
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", text.c_str(), tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace starling
