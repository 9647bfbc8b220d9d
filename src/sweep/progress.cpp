#include "starling/sweep/progress.hpp"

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
    : total_(total), resumed_(resumed), line_(quiet, 0.0, 0.25) {}

void SweepProgress::update(std::size_t done, std::size_t failed) {
  if (line_.due()) print(done, failed, false);
}

void SweepProgress::finish(std::size_t done, std::size_t failed) { print(done, failed, true); }

void SweepProgress::print(std::size_t done, std::size_t failed, bool final) {
  const double elapsed = line_.elapsed();
  const std::size_t fresh = done > resumed_ ? done - resumed_ : 0;
  const double rate = elapsed > 0 && fresh > 0 ? double(fresh) / elapsed : 0.0;
  constexpr int width = 24;
  const int filled = total_ ? static_cast<int>(width * double(done) / double(total_)) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '-');
  const std::string eta = rate > 0 ? format_duration(double(total_ - done) / rate) : "?";
  char text[256];
  int n = std::snprintf(text, sizeof text, "[%s] %zu/%zu runs", bar.c_str(), done, total_);
  if (resumed_) n += std::snprintf(text + n, sizeof text - n, " (%zu resumed)", resumed_);
  std::snprintf(text + n, sizeof text - n, ", %zu failed, %.2f runs/s, %s %s", failed, rate, final ? "took" : "ETA",
                final ? format_duration(elapsed).c_str() : eta.c_str());
  line_.print(text, final);
}

}  // namespace starling::sweep
