#include "starling/control/local_following.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace starling {
namespace {

NeighbourBroadcast at(int id, const Vec3& q, const Vec3& p) { return {id, q, p, Mode::collective}; }

TEST(FollowingThreshold, MatchesModelReferenceValues) {
  // docs/SPEC.md §12: C* = exp(-alpha phi), alpha = 2.5.
  EXPECT_NEAR(following_threshold(1.0, 2.5, ThresholdForm::exp_neg), 0.08208, 1e-5);
  EXPECT_NEAR(following_threshold(0.0, 2.5, ThresholdForm::exp_neg), 1.0, 1e-12);
  EXPECT_NEAR(following_threshold(1.0, 2.5, ThresholdForm::exp_pos), std::exp(2.5), 1e-12);
  EXPECT_NEAR(following_threshold(1.0, 2.5, ThresholdForm::exp_one_minus), 1.0, 1e-12);
}

TEST(EvaluationIndex, GrowsWithClosenessAndHeadingDifference) {
  const Vec3 e0(1, 0, 0), e90(0, 1, 0);
  EXPECT_NEAR(evaluation_index(2.0, e0, e0, 0.5, 2.0, IndexForm::norm), 0.25, 1e-12);
  EXPECT_NEAR(evaluation_index(2.0, e0, e90, 0.5, 2.0, IndexForm::norm), 0.25 + 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(evaluation_index(2.0, e0, e90, 0.5, 2.0, IndexForm::one_minus_cos), 2.25, 1e-12);
  EXPECT_NEAR(evaluation_index(2.0, e0, e0, 0.5, 2.0, IndexForm::minus_dot), -1.75, 1e-12);
  EXPECT_GT(evaluation_index(1.0, e0, e0, 0.5, 2.0, IndexForm::norm), evaluation_index(4.0, e0, e0, 0.5, 2.0, IndexForm::norm));
}

/// phi_i of a UAV at the origin flying p, as choose_local_leader gives it.
double local_order(const Vec3& p, const std::vector<NeighbourBroadcast>& n, bool include_self,
                   bool evading_only = false) {
  StarlingParams params;
  params.local_order_includes_self = include_self;
  SelfState self;
  self.p = p;
  return choose_local_leader(self, n, params, evading_only).phi;
}

TEST(LocalOrder, IncludesSelfAndIsOneWhenAligned) {
  const Vec3 p(5, 0, 0);
  std::vector<NeighbourBroadcast> n = {at(1, {3, 0, 0}, p), at(2, {0, 3, 0}, p)};
  EXPECT_NEAR(local_order(p, n, true), 1.0, 1e-12);
  EXPECT_NEAR(local_order(p, n, false), 2.0 / 3.0, 1e-12);
  // One neighbour opposite: self + it cancel.
  std::vector<NeighbourBroadcast> opposite = {at(1, {3, 0, 0}, -p)};
  EXPECT_NEAR(local_order(p, opposite, true), 0.0, 1e-12);
  // Alone: phi = 1 with self included (>= 1 / (N + 1)).
  EXPECT_NEAR(local_order(p, {}, true), 1.0, 1e-12);
}

TEST(LocalOrder, CountsEveryNeighbourWithinROnlyWhateverTheCandidates) {
  const Vec3 p(5, 0, 0);
  // Beyond R = 15 m (3-D): not counted. Within it, counted even when only
  // evaders may lead and none evades.
  std::vector<NeighbourBroadcast> n = {at(1, {3, 0, 0}, -p), at(2, {0, 0, 15.5}, -p)};
  EXPECT_NEAR(local_order(p, n, false), 1.0 / 2.0, 1e-12);
  EXPECT_NEAR(local_order(p, n, false, true), 1.0 / 2.0, 1e-12);
  EXPECT_NEAR(local_order(p, n, true, true), 0.0, 1e-12);
}

TEST(LocalLeader, SharplyTurnedNeighbourIsChosen) {
  StarlingParams params;
  SelfState self;
  self.id = 0;
  self.p = {8, 0, 0};
  // Ten neighbours 6-9 m away flying like i; number 7 has turned 90 degrees.
  std::vector<NeighbourBroadcast> n;
  for (int j = 1; j <= 10; ++j) n.push_back(at(j, {0.0, 6.0 + 0.3 * j, 0.0}, j == 7 ? Vec3(0, 8, 0) : Vec3(8, 0, 0)));
  const LeaderChoice c = choose_local_leader(self, n, params, false);
  ASSERT_TRUE(c.found());
  EXPECT_EQ(n[static_cast<std::size_t>(c.neighbour)].id, 7);
  EXPECT_GE(c.index, c.threshold);
}

TEST(LocalLeader, TiesGoToTheSmallestId) {
  StarlingParams params;
  SelfState self;
  self.p = {8, 0, 0};
  std::vector<NeighbourBroadcast> n = {at(3, {0, 4, 0}, {0, 8, 0}), at(5, {0, -4, 0}, {0, 8, 0})};
  const LeaderChoice c = choose_local_leader(self, n, params, false);
  ASSERT_TRUE(c.found());
  EXPECT_EQ(n[static_cast<std::size_t>(c.neighbour)].id, 3);
}

TEST(LocalLeader, NoneBelowThreshold) {
  // With C* = exp(+alpha phi) (the `threshold_form: exp_pos` switch) an ordered flock never triggers.
  StarlingParams params;
  params.threshold_form = ThresholdForm::exp_pos;
  SelfState self;
  self.p = {8, 0, 0};
  std::vector<NeighbourBroadcast> n = {at(1, {0, 4, 0}, {8, 0, 0})};
  EXPECT_FALSE(choose_local_leader(self, n, params, false).found());
}

TEST(LocalLeader, EvadingOnlyRestrictsCandidates) {
  StarlingParams params;
  SelfState self;
  self.p = {8, 0, 0};
  std::vector<NeighbourBroadcast> n = {at(1, {0, 2, 0}, {8, 0, 0}), {2, {0, 9, 0}, {6, 6, 0}, Mode::evasion}};
  const LeaderChoice c = choose_local_leader(self, n, params, true);
  ASSERT_TRUE(c.found());
  EXPECT_EQ(n[static_cast<std::size_t>(c.neighbour)].id, 2);
  std::vector<NeighbourBroadcast> none = {at(1, {0, 2, 0}, {0, 8, 0})};
  EXPECT_FALSE(choose_local_leader(self, none, params, true).found());
}

}  // namespace
}  // namespace starling
