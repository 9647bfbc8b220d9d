// Sample statistics of the sweep's aggregate table against reference values
// (Student-t quantiles from standard tables, Wilson interval by hand).

#include <gtest/gtest.h>

#include <cmath>

#include "starling/sweep/statistics.hpp"

namespace starling::sweep {
namespace {

TEST(SweepStatistics, StudentTCriticalValuesMatchTables) {
  // Two-sided 95%: t(0.975, df). Closed forms for df = 1 (tan) and df = 2.
  EXPECT_NEAR(t_critical(0.05, 1), std::tan(0.475 * 3.14159265358979323846), 1e-9);
  EXPECT_NEAR(t_critical(0.05, 2), 0.95 / std::sqrt(2 * 0.975 * 0.025), 1e-10);
  // Printed tables (6 decimals).
  EXPECT_NEAR(t_critical(0.05, 3), 3.182446, 1e-6);
  EXPECT_NEAR(t_critical(0.05, 10), 2.228139, 1e-6);
  EXPECT_NEAR(t_critical(0.05, 99), 1.984217, 1e-6);
  EXPECT_NEAR(t_critical(0.01, 5), 4.032143, 1e-6);
  // Large df tends to the normal quantile.
  EXPECT_NEAR(t_critical(0.05, 100000), 1.959963984540054, 1e-4);
}

TEST(SweepStatistics, IncompleteBetaKnownValues) {
  EXPECT_DOUBLE_EQ(incomplete_beta(0.0, 2, 3), 0.0);
  EXPECT_DOUBLE_EQ(incomplete_beta(1.0, 2, 3), 1.0);
  EXPECT_NEAR(incomplete_beta(0.5, 1, 1), 0.5, 1e-14);               // uniform
  EXPECT_NEAR(incomplete_beta(0.3, 2, 1), 0.09, 1e-14);              // x^2
  EXPECT_NEAR(incomplete_beta(0.5, 2.5, 2.5), 0.5, 1e-14);           // symmetric
}

TEST(SweepStatistics, MeanStdAndIntervalOfASample) {
  const SampleStats s = sample_stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  ASSERT_TRUE(s.std && s.ci_low && s.ci_high);
  EXPECT_NEAR(*s.std, std::sqrt(5.0 / 3.0), 1e-15);
  const double half = t_critical(0.05, 3) * std::sqrt(5.0 / 3.0) / 2.0;
  EXPECT_NEAR(*s.ci_low, 2.5 - half, 1e-14);
  EXPECT_NEAR(*s.ci_high, 2.5 + half, 1e-14);
}

TEST(SweepStatistics, ConstantAndTinySamples) {
  const SampleStats c = sample_stats({0.025, 0.025, 0.025});
  EXPECT_EQ(c.mean, 0.025);  // exact, not 0.025000000000000005
  EXPECT_EQ(*c.std, 0.0);
  const SampleStats one = sample_stats({7.0});
  EXPECT_EQ(one.mean, 7.0);
  EXPECT_FALSE(one.std.has_value());
  EXPECT_FALSE(one.ci_low.has_value());
  EXPECT_EQ(sample_stats({}).n, 0u);
}

TEST(SweepStatistics, WilsonInterval) {
  const RateInterval all = wilson_interval(3, 3);
  EXPECT_DOUBLE_EQ(all.rate, 1.0);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  const double z2 = 1.959963984540054 * 1.959963984540054;
  EXPECT_NEAR(all.low, 1.0 / (1.0 + z2 / 3.0), 1e-14);  // n = successes: low = 1 / (1 + z^2 / n)
  const RateInterval half = wilson_interval(50, 100);
  EXPECT_NEAR(half.low + half.high, 1.0, 1e-14);       // symmetric about 1/2
  EXPECT_NEAR(half.low, 0.40383, 1e-5);
  EXPECT_DOUBLE_EQ(wilson_interval(0, 10).low, 0.0);
}

}  // namespace
}  // namespace starling::sweep
