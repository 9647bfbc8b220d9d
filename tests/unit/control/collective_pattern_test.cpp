#include "starling/control/collective_pattern.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace starling {
namespace {

NeighbourBroadcast at(int id, const Vec3& q, const Vec3& p = {5, 0, 0}) { return {id, q, p, Mode::collective}; }

TEST(PositionGain, MatchesModelReferenceValues) {
  // docs/SPEC.md §12: g(r) = d/r - (d/r)^3 with d = 5.
  EXPECT_NEAR(position_gain(5.0, 5.0, PositionForm::scaled), 0.0, 1e-12);
  EXPECT_NEAR(position_gain(2.5, 5.0, PositionForm::scaled), -6.0, 1e-12);
  EXPECT_NEAR(position_gain(4.0, 5.0, PositionForm::scaled), -0.70313, 1e-5);
  EXPECT_NEAR(position_gain(8.660, 5.0, PositionForm::scaled), 0.38490, 1e-5);
  EXPECT_NEAR(position_gain(15.0, 5.0, PositionForm::scaled), 0.29630, 1e-5);
  EXPECT_NEAR(position_gain(15.0, 5.0, PositionForm::per_metre), 0.05926, 1e-5);
  // The printed form has its zero at 1 m.
  EXPECT_NEAR(position_gain(1.0, 5.0, PositionForm::raw), 0.0, 1e-12);
}

TEST(PositionForce, TwoUavsAtSpacingDFeelNothingCloserRepelFartherAttract) {
  const Vec3 qi(0, 0, 0);
  auto force_at = [&](double r) {
    std::vector<NeighbourBroadcast> n = {at(1, {r, 0, 0})};
    return position_force(qi, n, 15.0, 5.0, PositionForm::scaled, PositionDirection::unit);
  };
  EXPECT_NEAR(force_at(5.0).norm(), 0.0, 1e-12);
  EXPECT_LT(force_at(3.0).x(), 0.0);  // pushed away from the neighbour at +x
  EXPECT_GT(force_at(8.0).x(), 0.0);  // pulled toward it
  EXPECT_NEAR(force_at(2.5).x(), -6.0, 1e-12);
  EXPECT_NEAR(force_at(8.0).y(), 0.0, 1e-12);
}

TEST(PositionForce, OnlyNeighboursWithinRCount) {
  std::vector<NeighbourBroadcast> n = {at(1, {16, 0, 0}), at(2, {0, 0, 15.0})};
  const Vec3 f = position_force(Vec3::Zero(), n, 15.0, 5.0, PositionForm::scaled, PositionDirection::unit);
  EXPECT_DOUBLE_EQ(f.x(), 0.0);
  EXPECT_NEAR(f.z(), 0.29630, 1e-5);  // 3-D distance, the boundary is inside
}

TEST(PositionForce, OffsetDirectionScalesWithDistance) {
  std::vector<NeighbourBroadcast> n = {at(1, {8, 0, 0})};
  const Vec3 unit = position_force(Vec3::Zero(), n, 15.0, 5.0, PositionForm::scaled, PositionDirection::unit);
  const Vec3 offset = position_force(Vec3::Zero(), n, 15.0, 5.0, PositionForm::scaled, PositionDirection::offset);
  EXPECT_NEAR(offset.x(), 8.0 * unit.x(), 1e-12);
}

TEST(PositionForce, CoincidentNeighbourIsSkipped) {
  std::vector<NeighbourBroadcast> n = {at(1, {0, 0, 0})};
  const Vec3 f = position_force(Vec3::Zero(), n, 15.0, 5.0, PositionForm::scaled, PositionDirection::unit);
  EXPECT_TRUE(all_finite(f));
  EXPECT_DOUBLE_EQ(f.norm(), 0.0);
}

TEST(Alignment, IdenticalVelocitiesGiveZero) {
  const Vec3 p(6, 6, 4);
  std::vector<NeighbourBroadcast> n = {at(1, {3, 0, 0}, p), at(2, {0, 4, 1}, p), at(3, {-2, -2, 0}, p)};
  EXPECT_DOUBLE_EQ(alignment_error(Vec3::Zero(), p, n, 15.0, true).norm(), 0.0);
  EXPECT_DOUBLE_EQ(alignment_error(Vec3::Zero(), p, n, 15.0, false).norm(), 0.0);
}

TEST(Alignment, AveragedOrSummedOverNeighbours) {
  const Vec3 pi(10, 0, 0);
  std::vector<NeighbourBroadcast> n = {at(1, {3, 0, 0}, {8, 0, 0}), at(2, {0, 4, 0}, {6, 0, 0}),
                                       at(3, {20, 0, 0}, {0, 0, 0})};  // the last is out of R
  EXPECT_NEAR(alignment_error(Vec3::Zero(), pi, n, 15.0, true).x(), 3.0, 1e-12);   // mean of 2 and 4
  EXPECT_NEAR(alignment_error(Vec3::Zero(), pi, n, 15.0, false).x(), 6.0, 1e-12);  // sum
  EXPECT_DOUBLE_EQ(alignment_error(Vec3::Zero(), pi, {}, 15.0, true).norm(), 0.0);
}

}  // namespace
}  // namespace starling
