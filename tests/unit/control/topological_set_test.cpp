#include "starling/control/topological_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace starling {
namespace {

NeighbourBroadcast at(int id, double x) { return {id, Vec3(x, 0, 0), Vec3(8, 0, 0), Mode::collective}; }

std::vector<int> ids(std::span<const NeighbourBroadcast> set) {
  std::vector<int> out;
  for (const NeighbourBroadcast& n : set) out.push_back(n.id);
  return out;
}

TEST(NearestNeighbours, KeepsTheKNearestWithinRInIdOrder) {
  // Distances by id: 1: 9 m, 2: 3 m, 3: 14 m, 4: 1 m, 5: 20 m (beyond R), 6: 6 m.
  const std::vector<NeighbourBroadcast> n = {at(1, 9), at(2, -3), at(3, 14), at(4, 1), at(5, 20), at(6, -6)};
  TopologicalBuffer buffer;
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 3, buffer)), (std::vector<int>{2, 4, 6}));
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 1, buffer)), (std::vector<int>{4}));
  // More room than neighbours within R: all of them, never the one beyond R.
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 64, buffer)), (std::vector<int>{1, 2, 3, 4, 6}));
  EXPECT_TRUE(nearest_neighbours(Vec3::Zero(), n, 0.5, 7, buffer).empty());
  EXPECT_TRUE(nearest_neighbours(Vec3::Zero(), {}, 15.0, 7, buffer).empty());
}

TEST(NearestNeighbours, OfTwoAtTheSameDistanceTheSmallerIdIsKept) {
  const std::vector<NeighbourBroadcast> n = {at(3, 5), at(7, -5), at(9, 2), at(11, 5)};
  TopologicalBuffer buffer;
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 2, buffer)), (std::vector<int>{3, 9}));
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 3, buffer)), (std::vector<int>{3, 7, 9}));
}

TEST(NearestNeighbours, UsesThreeDimensionalDistance) {
  const std::vector<NeighbourBroadcast> n = {{1, Vec3(3, 0, 0), Vec3::Zero(), Mode::collective},
                                             {2, Vec3(2, 0, 4), Vec3::Zero(), Mode::collective}};  // 4.47 m
  TopologicalBuffer buffer;
  EXPECT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, 15.0, 1, buffer)), (std::vector<int>{1}));
}

// Against the definition: sort by (distance, input index), keep the first k
// within R, return them in input order. Coordinates on a coarse integer grid,
// so many neighbours tie at the k-th distance.
TEST(NearestNeighbours, AgreesWithSortingOnInboxesFullOfTies) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(-4, 4), size(0, 90), k_of(1, 12);
  TopologicalBuffer buffer;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<NeighbourBroadcast> n;
    const int count = size(rng);
    for (int j = 0; j < count; ++j)
      n.push_back({j, Vec3(coordinate(rng), coordinate(rng), coordinate(rng)), Vec3::Zero(), Mode::collective});
    const int k = k_of(rng);
    const double R = 1.0 + trial % 6;
    std::vector<std::pair<double, int>> by_distance;
    for (int j = 0; j < count; ++j) {
      const double r2 = n[static_cast<std::size_t>(j)].q.squaredNorm();
      if (r2 <= R * R) by_distance.emplace_back(r2, j);
    }
    std::sort(by_distance.begin(), by_distance.end());
    by_distance.resize(std::min<std::size_t>(by_distance.size(), static_cast<std::size_t>(k)));
    std::vector<int> want;
    for (const auto& [r2, j] : by_distance) want.push_back(j);
    std::sort(want.begin(), want.end());
    ASSERT_EQ(ids(nearest_neighbours(Vec3::Zero(), n, R, k, buffer)), want) << "trial " << trial;
  }
}

}  // namespace
}  // namespace starling
