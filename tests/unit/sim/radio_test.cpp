// The imperfect radio: loss within its binomial interval, delay and dead
// reckoning, timeout (explicit and automatic), broadcast rate.

#include "starling/sim/radio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace starling {
namespace {

constexpr double kDt = 0.025;

std::vector<NeighbourBroadcast> table(int n) {
  std::vector<NeighbourBroadcast> t(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) t[static_cast<std::size_t>(j)] = {j, Vec3(j, 0, 0), Vec3(1, 2, 0), Mode::collective};
  return t;
}

TEST(Radio, IdealByDefault) {
  const Radio r(RadioConfig{}, kDt, 1);
  EXPECT_TRUE(r.ideal());
  EXPECT_EQ(r.delay_steps(), 0);
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(r.sends_at(k));
}

TEST(Radio, LossFractionFallsInItsBinomialInterval) {
  RadioConfig c;
  c.loss = 0.07;
  Radio r(c, kDt, 5);
  RadioMemory m;
  const auto sent = table(200);
  std::vector<int> heard(199);
  std::iota(heard.begin(), heard.end(), 1);
  RadioTotals t;
  for (int k = 0; k < 500; ++k) r.receive(m, 0, k, heard, sent, t);
  ASSERT_EQ(t.in_range, 500 * 199);
  EXPECT_EQ(t.received + t.lost, t.in_range);
  const double n = static_cast<double>(t.in_range);
  const double half = 3.29 * std::sqrt(c.loss * (1 - c.loss) / n);  // 99.9 % interval
  EXPECT_NEAR(static_cast<double>(t.lost) / n, c.loss, half);
}

TEST(Radio, DelayedStatesAreExtrapolatedToNow) {
  RadioConfig c;
  c.delay = 0.05;
  Radio r(c, kDt, 1);
  RadioMemory m;
  EXPECT_FALSE(r.ideal());
  EXPECT_EQ(r.delay_steps(), 2);
  const auto sent = table(3);
  const std::vector<int> heard = {0, 2};
  RadioTotals t;
  r.receive(m, 1, 10, heard, sent, t);
  std::vector<NeighbourBroadcast> in;
  r.inbox(m, 12, in);
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[0].id, 0);
  EXPECT_EQ(in[1].id, 2);
  EXPECT_NEAR(in[1].q.x(), 2.0 + 1.0 * 2 * kDt, 1e-12);
  EXPECT_NEAR(in[1].q.y(), 2.0 * 2 * kDt, 1e-12);
  EXPECT_EQ(in[1].p, sent[2].p);
}

TEST(Radio, ForgetsStatesOlderThanTheTimeout) {
  RadioConfig c;
  c.timeout = 0.5;  // 20 steps
  Radio r(c, kDt, 1);
  RadioMemory m;
  const auto sent = table(2);
  const std::vector<int> heard = {1};
  RadioTotals t;
  std::vector<NeighbourBroadcast> in;
  r.receive(m, 0, 0, heard, sent, t);
  r.forget(m, 20);
  r.inbox(m, 20, in);
  EXPECT_EQ(in.size(), 1u);
  r.forget(m, 21);
  r.inbox(m, 21, in);
  EXPECT_TRUE(in.empty());
}

TEST(Radio, AutomaticTimeoutKeepsAStateUntilTheNextShouldHaveArrived) {
  RadioConfig c;
  c.rate_hz = 10;  // every 4 steps
  c.delay = 0.025;
  Radio r(c, kDt, 1);
  RadioMemory m;
  const auto sent = table(2);
  const std::vector<int> heard = {1};
  RadioTotals t;
  std::vector<NeighbourBroadcast> in;
  r.receive(m, 0, 0, heard, sent, t);  // arrives at step 1, the next at step 5
  r.forget(m, 4);
  r.inbox(m, 4, in);
  EXPECT_EQ(in.size(), 1u);
  r.forget(m, 5);
  r.inbox(m, 5, in);
  EXPECT_TRUE(in.empty());
}

TEST(Radio, BroadcastsAtItsRate) {
  RadioConfig c;
  c.rate_hz = 10;
  const Radio r(c, kDt, 1);
  RadioMemory m;
  int sends = 0;
  for (int k = 0; k < 400; ++k) sends += r.sends_at(k);
  EXPECT_EQ(sends, 100);
  EXPECT_TRUE(r.sends_at(0));
  EXPECT_FALSE(r.sends_at(1));
  EXPECT_TRUE(r.sends_at(4));
}

}  // namespace
}  // namespace starling
