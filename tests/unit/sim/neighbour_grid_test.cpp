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

TEST(NeighbourGrid, SmallerRadiiAndDenseClustersAgreeWithBruteForce) {
  // Queries below the grid's maximum radius, a dense cluster (many per cell)
  // and points exactly on cell boundaries (multiples of the half-radius cells).
  Rng rng(5, 17);
  std::vector<Vec3> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4));
  for (int i = 0; i < 200; ++i) pts.emplace_back(rng.uniform(-60, 60), rng.uniform(-60, 60), rng.uniform(-60, 60));
  for (int i = -3; i <= 3; ++i) pts.emplace_back(7.5 * i, -7.5 * i, 15.0 * i);
  NeighbourGrid grid(15.0);
  grid.build(pts);
  std::vector<int> got;
  for (double radius : {15.0, 7.5, 3.0, 0.5}) {
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
      grid.query(i, radius, got);
      std::vector<int> want;
      for (int j = 0; j < static_cast<int>(pts.size()); ++j)
        if (j != i && (pts[j] - pts[i]).squaredNorm() <= radius * radius) want.push_back(j);
      ASSERT_EQ(got, want) << "point " << i << ", radius " << radius;
    }
  }
}

}  // namespace
}  // namespace starling
