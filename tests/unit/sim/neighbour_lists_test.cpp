#include "starling/sim/neighbour_lists.hpp"

#include <gtest/gtest.h>

#include "starling/common/rng.hpp"

namespace starling {
namespace {

/// One step of the lists at `pts`, checked against the grid for every point;
/// returns 1 if the lists were rebuilt.
int step_and_compare(NeighbourLists& lists, NeighbourGrid& grid, double radius, const std::vector<Vec3>& pts,
                     int step) {
  const bool rebuilt = lists.begin_step(pts);
  if (rebuilt)
    for (std::size_t i = 0; i < pts.size(); ++i) lists.refill(i);
  grid.build(pts);
  std::vector<int> got, want;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    lists.query(i, got);
    grid.query(static_cast<int>(i), radius, want);
    EXPECT_EQ(got, want) << "point " << i << " at step " << step;
    if (got != want) return rebuilt;  // one report per step is enough
  }
  return rebuilt;
}

/// Points flying random headings at up to `speed` per step, some in pairs at
/// exactly the query radius: the lists must answer as the grid does at every
/// step, whether or not they were rebuilt.
TEST(NeighbourLists, AnswerAsTheGridDoesAtEveryStepWhileThePointsMove) {
  constexpr double radius = 15.0, skin = 2.0;
  // Rebuilt once some point has moved skin / 2: at 0.02 per step only at the
  // start (0.8 in 40 steps), every few steps at 0.4, every step at 3.
  struct Case {
    double speed;
    int min_rebuilds, max_rebuilds;
  };
  for (const Case c : {Case{0.02, 1, 1}, Case{0.4, 6, 39}, Case{3.0, 40, 40}}) {
    const double speed = c.speed;
    SCOPED_TRACE(speed);
    Rng rng(11, 3);
    std::vector<Vec3> pts, vel;
    for (int i = 0; i < 300; ++i) {
      pts.emplace_back(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-10, 10));
      vel.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.2, 0.2));
    }
    pts[1] = pts[0] + Vec3(radius, 0, 0);  // on the edge, and moving together
    vel[1] = vel[0];
    NeighbourLists lists(radius, skin, pts.size(), 8);
    NeighbourGrid grid(radius);
    int rebuilds = 0;
    for (int step = 0; step < 40; ++step) {
      for (std::size_t i = 0; i < pts.size(); ++i) pts[i] += speed * vel[i].normalized();
      rebuilds += step_and_compare(lists, grid, radius, pts, step);
      }
    EXPECT_GE(rebuilds, c.min_rebuilds);
    EXPECT_LE(rebuilds, c.max_rebuilds);
  }
}

/// A flock flying on together: every point moves 3 per step (more than the
/// skin) plus a small move of its own. Only the moves relative to the mean
/// can change a pair's distance, so the lists hold for many steps, and still
/// answer as the grid does at every step.
TEST(NeighbourLists, AFlockFlyingOnTogetherKeepsItsLists) {
  constexpr double radius = 15.0, skin = 2.0;
  Rng rng(5, 8);
  std::vector<Vec3> pts, own;
  for (int i = 0; i < 300; ++i) {
    pts.emplace_back(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-10, 10));
    own.emplace_back(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized());
  }
  const Vec3 common(2.4, -1.8, 0.0);  // 3 per step
  NeighbourLists lists(radius, skin, pts.size(), 8);
  NeighbourGrid grid(radius);
  int rebuilds = 0;
  for (int step = 0; step < 40; ++step) {
    // Own moves of 0.05 per step: relative drift reaches skin / 2 = 1 after about 20 steps.
    for (std::size_t i = 0; i < pts.size(); ++i) pts[i] += common + 0.05 * own[i];
    rebuilds += step_and_compare(lists, grid, radius, pts, step);
  }
  EXPECT_GE(rebuilds, 2);  // the first build, and at least one as the own moves add up
  EXPECT_LE(rebuilds, 3);  // not every step, as the move alone (3 > skin) would ask
}

}  // namespace
}  // namespace starling
