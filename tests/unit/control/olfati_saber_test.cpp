#include "starling/control/olfati_saber.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace starling {
namespace {

DecisionInput input(const SelfState& self, std::span<const NeighbourBroadcast> n, std::span<const ObstacleEstimate> o) {
  DecisionInput in;
  in.self = self;
  in.neighbours = n;
  in.obstacles = o;
  in.leader = {self.q, self.p};  // no navigation error
  return in;
}

SelfState uav(const Vec3& q, const Vec3& p) {
  SelfState s;
  s.q = q;
  s.p = p;
  s.V = horizontal(p).norm();
  return s;
}

TEST(OlfatiSaber, TwoAgentsAtSpacingDFeelNoLatticeForce) {
  OlfatiSaberController c{OlfatiSaberParams{}};
  const Vec3 p(6, 6, 0);
  std::vector<NeighbourBroadcast> n = {{1, {5, 0, 0}, p, Mode::collective}};
  OlfatiSaberTerms t;
  const Decision d = c.decide(input(uav(Vec3::Zero(), p), n, {}), t);
  EXPECT_NEAR(t.u_alpha.norm(), 0.0, 1e-12);
  EXPECT_NEAR(d.u.norm(), 0.0, 1e-12);
  EXPECT_EQ(d.mode, Mode::collective);
  // Closer repels, farther (within r = 6) attracts.
  n[0].q = {4, 0, 0};
  c.decide(input(uav(Vec3::Zero(), p), n, {}), t = {});
  EXPECT_LT(t.u_alpha.x(), 0.0);
  n[0].q = {5.7, 0, 0};
  c.decide(input(uav(Vec3::Zero(), p), n, {}), t = {});
  EXPECT_GT(t.u_alpha.x(), 0.0);
  // Beyond r nothing.
  n[0].q = {7, 0, 0};
  c.decide(input(uav(Vec3::Zero(), p), n, {}), t = {});
  EXPECT_DOUBLE_EQ(t.u_alpha.norm(), 0.0);
}

TEST(OlfatiSaber, BetaTermRepelsFromACylinderSurface) {
  OlfatiSaberController c{OlfatiSaberParams{}};
  ObstacleEstimate o;
  o.track_id = 0;
  o.center = {0, 0};
  o.radius = 10;
  // 2 m from the surface, flying along it (+y): pushed outward (+x).
  std::vector<ObstacleEstimate> obstacles = {o};
  OlfatiSaberTerms t;
  const Decision d = c.decide(input(uav({12, 0, 0}, {0, 8, 0}), {}, obstacles), t);
  EXPECT_GT(t.u_beta.x(), 0.0);
  EXPECT_EQ(t.beta_neighbours, 1);
  EXPECT_EQ(d.mode, Mode::evasion);
  // Beyond d' = 5 m from the surface: no beta-neighbour.
  c.decide(input(uav({16.5, 0, 0}, {0, 8, 0}), {}, obstacles), t = {});
  EXPECT_EQ(t.beta_neighbours, 0);
  EXPECT_DOUBLE_EQ(t.u_beta.norm(), 0.0);
}

TEST(OlfatiSaber, GammaTermTracksTheLeader) {
  OlfatiSaberParams p;
  OlfatiSaberController c{p};
  DecisionInput in = input(uav({1, 0, 0}, {5, 0, 0}), {}, {});
  in.leader = {Vec3::Zero(), Vec3(6, 0, 0)};
  OlfatiSaberTerms t;
  c.decide(in, t);
  EXPECT_NEAR((t.u_gamma - Vec3(-1 + 2, 0, 0)).norm(), 0.0, 1e-12);
  p.gamma_form = GammaForm::sigma1;
  OlfatiSaberController s{p};
  s.decide(in, t = {});
  EXPECT_NEAR(t.u_gamma.x(), -1.0 / std::sqrt(2.0) + 2.0, 1e-12);
}

}  // namespace
}  // namespace starling
