#include "starling/sim/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include "starling/common/rng.hpp"

namespace starling {
namespace {

TEST(NeighbourGrid, AgreesWithBruteForce) {
  Rng rng(7, 99);
  std::vector<Vec3> pts;
  for (int i = 0; i < 400; ++i) pts.emplace_back(rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-10, 10));
  NeighbourGrid grid(15.0);
  grid.build(pts);
  std::vector<int> got;
  for (int i = 0; i < 400; ++i) {
    grid.query(i, 15.0, got);
    std::vector<int> want;
    for (int j = 0; j < 400; ++j) {
      const double d = (pts[j] - pts[i]).norm();
      if (j != i && d <= 15.0) want.push_back(j);
    }
    ASSERT_EQ(got, want) << "point " << i;
  }
}

TEST(NeighbourGrid, NegativeCoordinatesAndSinglePoint) {
  NeighbourGrid grid(5.0);
  std::vector<Vec3> one{Vec3(-3, -3, -3)};
  grid.build(one);
  std::vector<int> got;
  grid.query(0, 5.0, got);
  EXPECT_TRUE(got.empty());
}

}  // namespace
}  // namespace starling
