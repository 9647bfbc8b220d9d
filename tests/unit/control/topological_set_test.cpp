#include "starling/control/topological_set.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace starling
