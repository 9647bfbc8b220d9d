#include "starling/sweep/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace starling::sweep {

std::string format_duration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  return buf;
}

SweepProgress::SweepProgress(std::size_t total, std::size_t resumed, bool quiet)
    : total_(total), resumed_(resumed), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1), start_(Clock::now()),
      last_(start_) {}

void SweepProgress::update(std::size_t done, std::size_t failed) {
  if (quiet_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (shown_ && since < (tty_ ? 0.25 : 10.0)) return;
  if (!shown_ && !tty_ && since < 10.0) return;
  last_ = now;
  print(done, failed, false);
}

void SweepProgress::finish(std::size_t done, std::size_t failed) {
  if (quiet_) return;
  print(done, failed, true);
}

void SweepProgress::print(std::size_t done, std::size_t failed, bool final) {
  shown_ = true;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::size_t fresh = done > resumed_ ? done - resumed_ : 0;
  const double rate = elapsed > 0 && fresh > 0 ? double(fresh) / elapsed : 0.0;
  constexpr int width = 24;
  const int filled = total_ ? static_cast<int>(width * double(done) / double(total_)) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '-');
  std::string eta = rate > 0 ? format_duration(double(total_ - done) / rate) : "?";
  std::fprintf(stderr, "%s[%s] %zu/%zu runs", tty_ ? "\r" : "", bar.c_str(), done, total_);
  if (resumed_) std::fprintf(stderr, " (%zu resumed)", resumed_);
  std::fprintf(stderr, ", %zu failed, %.2f runs/s, %s %s%s", failed, rate, final ? "took" : "ETA",
               final ? format_duration(elapsed).c_str() : eta.c_str(), tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace starling::sweep
