// Wind: the gust process's sd and correlation time, and the drift of a UAV
// that flies without commands (Simulation adds dt * wind to the air path).

#include "starling/vehicle/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "starling/vehicle/fixed_wing.hpp"

namespace starling {
namespace {

constexpr double kDt = 0.025;

TEST(Wind, GustHasItsSdAndCorrelationTime) {
  WindConfig c;
  c.turbulence = 0.5;
  c.gust_time = 1.0;
  const WindModel w(c, kDt, 11);
  const int lag = static_cast<int>(c.gust_time / kDt);
  double s = 0, s2 = 0, sab = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    Vec3 g = w.initial_gust(i);
    const double a = g.z();
    for (int k = 1; k <= lag; ++k) g = w.next_gust(g, i, k);
    s += a, s2 += a * a, sab += a * g.z();
  }
  const double var = s2 / n - (s / n) * (s / n);
  EXPECT_NEAR(std::sqrt(var), 0.5, 0.01);
  EXPECT_NEAR(sab / n / var, std::exp(-1.0), 0.025);
}

TEST(Wind, AUavWithoutCommandsDriftsByTheMeanWind) {
  WindConfig c;
  c.mean = Vec3(3.0, -1.0, 0.5);
  const WindModel w(c, kDt, 1);
  VehicleParams p;
  UavState still, windy;
  still.V = windy.V = 12.0;
  still.psi = windy.psi = 0.3;
  still.position = windy.position = Vec3(0, 0, 50);
  Vec3 gust = w.initial_gust(0);
  const int steps = 400;  // 10 s
  for (int k = 0; k < steps; ++k) {
    // No command: hold speed, heading and altitude (the autopilot's own setpoints).
    const AutopilotCommand hold_still{still.V, still.psi, still.position.z()};
    still = integrate(still, hold_still, p, kDt);
    const AutopilotCommand hold_windy{windy.V, windy.psi, windy.position.z()};
    windy = integrate(windy, hold_windy, p, kDt);
    windy.position += kDt * w.wind(gust);  // as the decide-and-integrate phase (src/sim/phase_decide.cpp)
    gust = w.next_gust(gust, 0, k + 1);
  }
  // The altitude hold fights the vertical wind; the horizontal drift is exact.
  const Vec3 drift = windy.position - still.position;
  EXPECT_NEAR(drift.x(), 3.0 * steps * kDt, 1e-9);
  EXPECT_NEAR(drift.y(), -1.0 * steps * kDt, 1e-9);
}

TEST(Wind, StillAirByDefault) {
  const WindModel w(WindConfig{}, kDt, 1);
  EXPECT_FALSE(w.active());
  EXPECT_EQ(w.wind(w.initial_gust(3)), Vec3::Zero());
}

}  // namespace
}  // namespace starling
