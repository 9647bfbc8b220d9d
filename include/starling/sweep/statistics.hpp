#pragma once
// Sample statistics of the aggregate table: mean, sample standard deviation,
// Student-t 95% confidence interval of the mean, Wilson interval of a rate.
// Deterministic: a fixed summation order and a bisection with a fixed count.

#include <cstddef>
#include <optional>
#include <vector>

namespace starling::sweep {

struct SampleStats {
  std::size_t n = 0;
  double mean = 0.0;
  std::optional<double> std;      ///< sample standard deviation (n - 1); none for n < 2
  std::optional<double> ci_low;   ///< mean - t(0.975, n-1) std / sqrt(n); none for n < 2
  std::optional<double> ci_high;
};

/// Statistics of `values` in the given order (n == 0: mean 0, nothing else).
SampleStats sample_stats(const std::vector<double>& values);

/// Two-sided quantile t such that P(|T| <= t) = 1 - alpha for Student's t with
/// `df` >= 1 degrees of freedom (t_critical(0.05, 2) = 4.3027).
double t_critical(double alpha, int df);

/// Regularised incomplete beta function I_x(a, b), x in [0, 1], a, b > 0.
double incomplete_beta(double x, double a, double b);

/// Wilson score 95% interval of a proportion successes / n (n > 0).
struct RateInterval {
  double rate = 0.0, low = 0.0, high = 0.0;
};
RateInterval wilson_interval(std::size_t successes, std::size_t n);

}  // namespace starling::sweep
