#include "starling/sweep/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace starling::sweep {

namespace {

/// Continued fraction of the incomplete beta (modified Lentz), valid for x < (a+1)/(a+b+2).
double beta_fraction(double x, double a, double b) {
  constexpr double tiny = 1e-300, eps = 1e-16;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 1000; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((a - 1.0 + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + 1.0 + m2));
    d = 1.0 + aa * d;
    if (std::fabs(d) < tiny) d = tiny;
    c = 1.0 + aa / c;
    if (std::fabs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::fabs(del - 1.0) < eps) break;
  }
  return h;
}

}  // namespace

double incomplete_beta(double x, double a, double b) {
  assert(a > 0 && b > 0);
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) +
                                b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(x, a, b) / a;
  return 1.0 - front * beta_fraction(1.0 - x, b, a) / b;
}

double t_critical(double alpha, int df) {
  assert(df >= 1 && alpha > 0 && alpha < 1);
  const double nu = df;
  // P(|T| > t) = I_{nu/(nu+t^2)}(nu/2, 1/2), decreasing in t: bisect on it.
  auto tail = [nu](double t) { return incomplete_beta(nu / (nu + t * t), nu / 2.0, 0.5); };
  double lo = 0.0, hi = 1.0;
  while (tail(hi) > alpha) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tail(mid) > alpha ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleStats sample_stats(const std::vector<double>& values) {
  SampleStats s;
  s.n = values.size();
  if (s.n == 0) return s;
  // Offsets from the first value: exact for constant samples, less cancellation otherwise.
  const double origin = values.front();
  double sum = 0.0;
  for (double v : values) sum += v - origin;
  s.mean = origin + sum / double(s.n);
  if (s.n < 2) return s;
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  const double sd = std::sqrt(ss / double(s.n - 1));
  s.std = sd;
  const double half = t_critical(0.05, static_cast<int>(s.n - 1)) * sd / std::sqrt(double(s.n));
  s.ci_low = s.mean - half;
  s.ci_high = s.mean + half;
  return s;
}

RateInterval wilson_interval(std::size_t successes, std::size_t n) {
  assert(n > 0);
  constexpr double z = 1.959963984540054;  // standard normal 97.5% quantile
  const double p = double(successes) / double(n), nn = double(n);
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  return {p, std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace starling::sweep
