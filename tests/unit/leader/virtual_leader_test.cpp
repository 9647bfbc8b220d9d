#include "starling/leader/virtual_leader.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace starling {
namespace {

Vec3 leader_at(const Scenario& s, double t) {
  const VirtualLeader l(s.leader);
  LeaderState state = l.initial();
  const auto steps = static_cast<int>(std::llround(t / s.dt));
  for (int k = 0; k < steps; ++k) l.advance(state, k * s.dt, s.dt);
  return state.ref.q;
}

TEST(VirtualLeader, EllipseMatchesTheClosedForm) {
  // The closed form of the scenario's velocity expressions, integrated: x = 160 (1 - cos(t/16)), ...
  const Scenario s = test::shipped_scenario("static_and_dynamic");
  const Vec3 a = leader_at(s, 25.0);
  EXPECT_NEAR(a.x(), 160 * (1 - std::cos(25.0 / 16)), 1e-6);
  EXPECT_NEAR(a.y(), 80 * std::sin(25.0 / 16), 1e-6);
  EXPECT_NEAR(a.z(), 10 * (1 - std::cos(25.0 / 5)), 1e-6);
  const Vec3 b = leader_at(s, 41.2);
  EXPECT_NEAR(b.x(), 295.0, 0.05);
  EXPECT_NEAR(b.y(), 42.94, 0.01);
  EXPECT_NEAR(b.z(), 13.77, 0.01);
}

TEST(VirtualLeader, StopAtClampsEachCoordinate) {
  const Scenario s = test::shipped_scenario("obstacle_dense");
  const VirtualLeader l(s.leader);
  LeaderState state = l.initial();
  for (int k = 0; k < 1600; ++k) l.advance(state, k * s.dt, s.dt);
  EXPECT_NEAR(state.ref.q.x(), 220, 1e-9);
  EXPECT_NEAR(state.ref.q.y(), 220, 1e-9);
  EXPECT_NEAR(state.ref.q.z(), 160, 1e-9);
  EXPECT_EQ(state.ref.p, Vec3::Zero());
  const Vec3 mid = leader_at(s, 36.675);  // x, y stop at 36.67 s; h keeps climbing
  EXPECT_NEAR(mid.x(), 220, 1e-9);
  EXPECT_NEAR(mid.z(), 146.7, 0.01);
}

TEST(VirtualLeader, RejectsUnknownVariables) {
  EXPECT_TRUE(LeaderVelocity::check_expression("t*2").empty());
  EXPECT_FALSE(LeaderVelocity::check_expression("y*2").empty());
}

}  // namespace
}  // namespace starling
