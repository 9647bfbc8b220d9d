// Trails keep one sample per period and only the last `length` seconds.

#include "starling/render/trail_history.hpp"

#include <gtest/gtest.h>

namespace starling::render {
namespace {

TEST(TrailHistory, SamplesEveryPeriodAndKeepsTheLastSeconds) {
  TrailHistory trails(1.0, 0.1);  // 10 samples
  std::vector<UavView> uavs(2);
  for (int k = 0; k <= 200; ++k) {  // 5 s at dt = 0.025
    const double t = k * 0.025;
    uavs[0].position = {t, 0, 0};
    uavs[1].position = {0, t, 0};
    trails.add(t, uavs);
  }
  std::vector<std::vector<Vec3>> out;
  trails.copy_to(out);
  ASSERT_EQ(out.size(), 2u);
  ASSERT_EQ(out[0].size(), 10u);
  EXPECT_NEAR(out[0].back().x(), 5.0, 1e-12);   // newest last
  EXPECT_NEAR(out[0].front().x(), 4.1, 1e-12);  // ten samples 0.1 s apart
  EXPECT_NEAR(out[1][4].y(), 4.5, 1e-12);
}

TEST(TrailHistory, EmptyUntilFirstSample) {
  TrailHistory trails;
  std::vector<std::vector<Vec3>> out(3);
  trails.copy_to(out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace starling::render
