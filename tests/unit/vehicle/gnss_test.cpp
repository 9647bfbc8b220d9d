// The own-state error model: stationary sd, correlation time, white velocity
// noise, and draws that depend only on (seed, UAV, step).

#include "starling/vehicle/gnss.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starling {
namespace {

constexpr double kDt = 0.025;

/// Position errors of `uavs` UAVs at steps 0 and `lag`, x axis.
void errors_at(const GnssModel& m, int uavs, int lag, int warmup, std::vector<double>& a, std::vector<double>& b) {
  for (int i = 0; i < uavs; ++i) {
    GnssError e = m.initial_error(i);
    for (int k = 1; k <= warmup; ++k) e = m.next_error(e, i, k);
    a.push_back(e.total().x());
    for (int k = warmup + 1; k <= warmup + lag; ++k) e = m.next_error(e, i, k);
    b.push_back(e.total().x());
  }
}

double sd(const std::vector<double>& x) {
  double s = 0, s2 = 0;
  for (double v : x) s += v, s2 += v * v;
  const double n = static_cast<double>(x.size());
  return std::sqrt(s2 / n - (s / n) * (s / n));
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double sab = 0, sa = 0, sb = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += a[i] * b[i], sa += a[i], sb += b[i], saa += a[i] * a[i], sbb += b[i] * b[i];
  }
  const double n = static_cast<double>(a.size());
  return (sab / n - sa / n * sb / n) / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

TEST(Gnss, PositionErrorHasItsSdAndCorrelationTime) {
  GnssConfig c;
  c.position_noise = 1.5;
  c.position_correlation_time = 2.0;  // short, so that the test is quick; the law does not depend on it
  const GnssModel m(c, kDt, 42);
  const int lag = static_cast<int>(c.position_correlation_time / kDt);  // one correlation time
  std::vector<double> a, b;
  errors_at(m, 20000, lag, 10, a, b);
  // sd of a sd estimate from n normal samples is sigma / sqrt(2n): 0.0075 m here; 4 of them.
  EXPECT_NEAR(sd(a), 1.5, 0.03);
  EXPECT_NEAR(sd(b), 1.5, 0.03);
  // Autocorrelation at lag T is exp(-1); its sampling sd is about (1 - r^2) / sqrt(n) = 0.006.
  EXPECT_NEAR(correlation(a, b), std::exp(-1.0), 0.025);
}

TEST(Gnss, VelocityNoiseIsWhiteWithItsSd) {
  GnssConfig c;
  c.velocity_noise = 0.1;
  const GnssModel m(c, kDt, 7);
  std::vector<double> a, b;
  for (int i = 0; i < 20000; ++i) {
    a.push_back(m.velocity_error(i, 100).y());
    b.push_back(m.velocity_error(i, 101).y());
  }
  EXPECT_NEAR(sd(a), 0.1, 0.002);
  EXPECT_NEAR(correlation(a, b), 0.0, 0.025);
}

TEST(Gnss, DrawsDependOnlyOnSeedUavAndStep) {
  GnssConfig c;
  c.position_noise = 1.0;
  c.velocity_noise = 0.1;
  const GnssModel m(c, kDt, 3), same(c, kDt, 3), other(c, kDt, 4);
  EXPECT_EQ(m.initial_error(5).total(), same.initial_error(5).total());
  const GnssError e{Vec3(1, 2, 3), Vec3(0, 0, 0)};
  EXPECT_EQ(m.next_error(e, 5, 9).total(), same.next_error(e, 5, 9).total());
  EXPECT_EQ(m.velocity_error(5, 9), same.velocity_error(5, 9));
  EXPECT_NE(m.initial_error(5).total(), other.initial_error(5).total());
  EXPECT_NE(m.velocity_error(5, 9), m.velocity_error(6, 9));
}

TEST(Gnss, TheCommonPartIsSharedAndTheOwnPartIsNot) {
  GnssConfig c;
  c.position_noise = 0.5;
  c.common_noise = 1.5;
  c.position_correlation_time = 2.0;
  const GnssModel m(c, kDt, 9);
  // Two UAVs' errors differ by their own parts only: sd sqrt(2) * 0.5 per axis.
  double d2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    GnssError a = m.initial_error(2 * i), b = m.initial_error(2 * i + 1);
    for (int k = 1; k <= 20; ++k) a = m.next_error(a, 2 * i, k), b = m.next_error(b, 2 * i + 1, k);
    EXPECT_EQ(a.common, b.common);
    d2 += (a.total() - b.total()).squaredNorm();
  }
  EXPECT_NEAR(std::sqrt(d2 / (3.0 * n)), std::sqrt(2.0) * 0.5, 0.02);
}

TEST(Gnss, OffByDefault) {
  const GnssModel m(GnssConfig{}, kDt, 1);
  EXPECT_FALSE(m.active());
  EXPECT_EQ(m.initial_error(0).total(), Vec3::Zero());
  EXPECT_EQ(m.velocity_error(0, 1), Vec3::Zero());
}

}  // namespace
}  // namespace starling
