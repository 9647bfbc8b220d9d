#include "starling/vehicle/fixed_wing.hpp"

#include <gtest/gtest.h>

namespace starling {
namespace {

TEST(InstructionSolver, MatchesModelReferenceValues) {
  // docs/MODEL.md §12: V = 10, psi = 0, hdot = 0, h = 0, u = (1, 2, 3).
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
