#include "starling/control/sigma_norm.hpp"

#include <gtest/gtest.h>

#include "starling/control/beta_agent.hpp"

namespace starling::os {
namespace {

TEST(SigmaNorm, MatchesModelReferenceValues) {
  // docs/SPEC.md §12, eps = 0.1.
  EXPECT_NEAR(sigma_norm(5.0, 0.1), 8.70829, 1e-5);
  EXPECT_NEAR(sigma_norm(6.0, 0.1), 11.44761, 1e-5);
  EXPECT_NEAR(sigma_norm(3.0, 0.1), 3.78405, 1e-5);
  EXPECT_NEAR(sigma_norm(15.0, 0.1), 38.47680, 1e-5);
  EXPECT_NEAR(sigma_norm(Vec3(3, 4, 0), 0.1), 8.70829, 1e-5);
}

TEST(SigmaNorm, GradientIsZOverSqrt) {
  const Vec3 z(3, 4, 0);
  EXPECT_NEAR((sigma_gradient(z, 0.1) - z / std::sqrt(1 + 0.1 * 25)).norm(), 0.0, 1e-12);
  // Equals z / (1 + eps |z|_sigma).
  EXPECT_NEAR((sigma_gradient(z, 0.1) - z / (1 + 0.1 * sigma_norm(z, 0.1))).norm(), 0.0, 1e-12);
}

TEST(Bump, MatchesModelReferenceValues) {
  EXPECT_DOUBLE_EQ(bump(0.1, 0.2), 1.0);
  EXPECT_NEAR(bump(0.6, 0.2), 0.5, 1e-12);
  EXPECT_NEAR(bump(1.0, 0.2), 0.0, 1e-12);
  EXPECT_NEAR(bump(1.0, 0.9), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(bump(1.5, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(bump(-0.1, 0.2), 0.0);
}

TEST(ActionFunctions, ZeroAtTheLatticeSpacingAndRepulsiveObstacleTerm) {
  const ActionParams p = ActionParams::make(0.1, 5, 5, 0.2, 0.9, 5, 6, 5);
  EXPECT_NEAR(action(0.0, 5, 5), 0.0, 1e-12);  // a = b: c = 0, phi(0) = 0
  EXPECT_NEAR(action(1.0, 5, 5), 5.0 * sigma_1(1.0), 1e-12);
  EXPECT_NEAR(phi_alpha(p.d_alpha, p), 0.0, 1e-12);
  EXPECT_LT(phi_alpha(sigma_norm(4.0, 0.1), p), 0.0);
  EXPECT_GT(phi_alpha(sigma_norm(5.5, 0.1), p), 0.0);
  EXPECT_DOUBLE_EQ(phi_alpha(p.r_alpha + 1.0, p), 0.0);
  EXPECT_LT(phi_beta(sigma_norm(2.0, 0.1), p), 0.0);
  EXPECT_DOUBLE_EQ(phi_beta(p.d_beta, p), 0.0);
  EXPECT_DOUBLE_EQ(phi_beta(p.d_beta + 1.0, p), 0.0);
}

TEST(BetaAgent, ProjectsOntoAStaticCylinder) {
  // UAV 5 m outside a cylinder of radius 10 at the origin, flying radially in and along.
  const auto b = project_on_cylinder({15, 0, 7}, {-3, 4, 1}, {0, 0}, 10.0, {0, 0});
  ASSERT_TRUE(b);
  EXPECT_NEAR((b->q - Vec3(10, 0, 7)).norm(), 0.0, 1e-12);
  // mu = 2/3 of the tangential velocity; the radial part is removed; hdot kept.
  EXPECT_NEAR((b->p - Vec3(0, 4.0 * 10 / 15, 1)).norm(), 0.0, 1e-12);
}

TEST(BetaAgent, MovingCylinderCarriesItsVelocity) {
  const auto b = project_on_cylinder({15, 0, 0}, {-3, 4, 0}, {0, 0}, 10.0, {0, 6});
  ASSERT_TRUE(b);
  // v + mu P (p - v) = (0, 6) + 2/3 (0, -2).
  EXPECT_NEAR((b->p - Vec3(0, 6 - 4.0 / 3.0, 0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(project_on_cylinder({0, 0, 0}, {1, 0, 0}, {0, 0}, 10.0, {0, 0}));
}

}  // namespace
}  // namespace starling::os
