#include "starling/vehicle/fixed_wing.hpp"

#include <gtest/gtest.h>

namespace starling {
namespace {

TEST(InstructionSolver, MatchesModelReferenceValues) {
  // docs/SPEC.md §12: V = 10, psi = 0, hdot = 0, h = 0, u = (1, 2, 3).
  VehicleParams p;
  UavState s;
  s.V = 10;
  const AutopilotCommand c = solve_instruction(s, {1, 2, 3}, p);
  EXPECT_DOUBLE_EQ(c.V_c, 15.0);
  EXPECT_DOUBLE_EQ(c.psi_c, 0.15);
  EXPECT_DOUBLE_EQ(c.h_c, 3.0);
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

UavState cruising(double V, double psi = 0.0) {
  UavState s;
  s.V = V;
  s.psi = psi;
  return s;
}

TEST(InstructionSolver, OneEulerStepRealisesTheCommandedAcceleration) {
  // docs/MODEL.md, Vehicle: with commands recomputed each step, Vdot = u_par, psidot = u_perp / V, hddot = u_h.
  VehicleParams p;
  const double dt = 0.025;
  for (double psi : {0.0, 0.7, -2.1}) {
    UavState s = cruising(10.0, psi);
    s.hdot = 1.0;
    s.position.z() = 20.0;
    const Vec3 u(0.8, -0.3, 0.5);
    const UavState n = integrate(s, solve_instruction(s, u, p), p, dt);
    const double u_par = u.x() * std::cos(psi) + u.y() * std::sin(psi);
    const double u_perp = -u.x() * std::sin(psi) + u.y() * std::cos(psi);
    EXPECT_NEAR((n.V - s.V) / dt, u_par, 1e-9);
    EXPECT_NEAR((n.psi - s.psi) / dt, u_perp / s.V, 1e-9);
    EXPECT_NEAR((n.hdot - s.hdot) / dt, u.z(), 1e-9);
  }
}

TEST(InstructionSolver, TimeConstantsCancelInTheClosedLoop) {
  VehicleParams a, b;
  b.tau_v = 2.0;
  b.tau_psi = 0.3;
  b.tau_hdot = 0.9;
  b.tau_h = 3.0;
  UavState s = cruising(8.0, 0.4);
  const Vec3 u(0.2, 0.4, -0.1);
  const UavState na = integrate(s, solve_instruction(s, u, a), a, 0.025);
  const UavState nb = integrate(s, solve_instruction(s, u, b), b, 0.025);
  EXPECT_NEAR(na.V, nb.V, 1e-12);
  EXPECT_NEAR(na.psi, nb.psi, 1e-12);
  EXPECT_NEAR(na.hdot, nb.hdot, 1e-12);
}

TEST(FixedWing, ConstantCommandConvergesWithTheAirspeedTimeConstant) {
  VehicleParams p;
  const double dt = 0.025;
  UavState s = cruising(6.0);
  AutopilotCommand c{12.0, 0.0, 0.0};
  // After one time constant a first-order lag covers 1 - 1/e of the step.
  const int steps = static_cast<int>(p.tau_v / dt);
  for (int k = 0; k < steps; ++k) s = integrate(s, c, p, dt);
  EXPECT_NEAR((s.V - 6.0) / 6.0, 1.0 - std::exp(-1.0), 0.01);
  for (int k = 0; k < 10 * steps; ++k) s = integrate(s, c, p, dt);
  EXPECT_NEAR(s.V, 12.0, 1e-3);
}

TEST(FixedWing, HeadingConvergesWithItsTimeConstant) {
  VehicleParams p;
  const double dt = 0.025;
  UavState s = cruising(15.0);
  AutopilotCommand c{15.0, 0.3, 0.0};  // small step: the turn-rate limit is not reached
  const int steps = static_cast<int>(p.tau_psi / dt);
  for (int k = 0; k < steps; ++k) s = integrate(s, c, p, dt);
  EXPECT_NEAR(s.psi / 0.3, 1.0 - std::exp(-1.0), 0.02);
}

TEST(FixedWing, AltitudeSettlesOnTheCommand) {
  VehicleParams p;
  UavState s = cruising(10.0);
  AutopilotCommand c{10.0, 0.0, 3.0};
  for (int k = 0; k < 2000; ++k) s = integrate(s, c, p, 0.025);
  EXPECT_NEAR(s.position.z(), 3.0, 1e-3);
  EXPECT_NEAR(s.hdot, 0.0, 1e-3);
}

TEST(FixedWing, ConstraintsHoldUnderSaturatingCommands) {
  VehicleParams p;
  const double dt = 0.025;
  UavState s = cruising(10.0);
  int turn_hits = 0;
  for (int k = 0; k < 4000; ++k) {
    // Alternate wildly saturating commands in every channel.
    const double sign = (k / 200) % 2 ? 1.0 : -1.0;
    const Vec3 u(sign * 500.0, -sign * 800.0, sign * 300.0);
    LimitHits hits;
    const UavState n = integrate(s, solve_instruction(s, u, p), p, dt, &hits);
    turn_hits += hits.turn_rate;
    ASSERT_GE(n.V, p.v_min);
    ASSERT_LE(n.V, p.v_max);
    ASSERT_GE(n.hdot, p.glide_min);
    ASSERT_LE(n.hdot, p.climb_max);
    ASSERT_LE(std::fabs(n.psi - s.psi) / dt, p.n_max * p.g / s.V + 1e-9);
    s = n;
  }
  EXPECT_GT(turn_hits, 100);  // the limit really acted
}

TEST(FixedWing, TurnRateLimitMatchesReferenceValues) {
  VehicleParams p;
  for (auto [V, limit] : {std::pair{5.0, 10.0}, std::pair{15.0, 10.0 / 3.0}}) {
    UavState s = cruising(V);
    const UavState n = integrate(s, AutopilotCommand{V, 100.0, 0.0}, p, 0.025);
    EXPECT_NEAR(n.psi / 0.025, limit, 1e-9);
  }
}

}  // namespace
}  // namespace starling

namespace starling {
namespace {

TEST(InstructionSolver, RearCommandsTurnOnlyWithTheExtension) {
  // Heading +x at 10 m/s; a command straight behind and one behind to the right.
  UavState s;
  s.V = 10;
  VehicleParams paper;
  VehicleParams turning;
  turning.rear_command_turn = true;
  // (24): straight behind gives no turn at all, only a speed command.
  EXPECT_DOUBLE_EQ(solve_instruction(s, {-4, 0, 0}, paper).psi_c, 0.0);
  // With the extension it turns left (straight behind) at the command's magnitude...
  EXPECT_DOUBLE_EQ(solve_instruction(s, {-4, 0, 0}, turning).psi_c, paper.tau_psi / 10 * 4);
  // ...and right when the command is behind to the right, with |u| = 5.
  EXPECT_DOUBLE_EQ(solve_instruction(s, {-3, -4, 0}, turning).psi_c, -paper.tau_psi / 10 * 5);
  EXPECT_DOUBLE_EQ(solve_instruction(s, {-3, -4, 0}, paper).psi_c, -paper.tau_psi / 10 * 4);
  // The speed command and commands ahead are the paper's either way.
  EXPECT_DOUBLE_EQ(solve_instruction(s, {-3, -4, 0}, turning).V_c, solve_instruction(s, {-3, -4, 0}, paper).V_c);
  EXPECT_DOUBLE_EQ(solve_instruction(s, {2, 1, 0}, turning).psi_c, solve_instruction(s, {2, 1, 0}, paper).psi_c);
}

}  // namespace
}  // namespace starling
