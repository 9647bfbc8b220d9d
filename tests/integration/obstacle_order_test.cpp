// No object identity reaches perception or the controllers: the same scene
// with its obstacles listed in another order gives the same run, apart from
// the obstacle ids in obstacles.csv (and the order of the resolved scenario).

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "support/test_support.hpp"

namespace starling {
namespace {

using test::read_text;
using test::run_cli;
using test::scratch_dir;

// A scene made for the test: every shape, moving and static, some close
// enough together that their clusters touch, across the leader's path.
const std::vector<std::string> kObstacles = {
    "  - {shape: cylinder, center: [40, 30], radius: 6, z: [-50, 400]}",
    "  - {shape: cylinder, center: [52, 38], radius: 3, z: [-50, 400]}",
    "  - {shape: sphere, center: [60, 62, 40], radius: 7}",
    "  - {shape: box, center: [80, 70, 50], size: [6, 14, 200]}",
    "  - {shape: cylinder, center: [95, 60], radius: 4, z: [-50, 400], motion: {type: constant_velocity, velocity: [-2, 3]}}",
    "  - {shape: cylinder, center: [30, 50], radius: 5, z: [-50, 400], motion: {type: back_and_forth, to: [50, 50], speed: 4}}",
};

std::filesystem::path write_scene(const std::filesystem::path& dir, const std::vector<std::string>& obstacles) {
  const auto file = dir / "scene.yaml";
  std::ofstream f(file);
  f << "name: order_scene\nseed: 3\nduration: 20\ndt: 0.025\nrecord_every: 4\n"
       "swarm: {count: 30, init: {x: [0, 10], y: [0, 10], h: [10, 20]}}\n"
       "controller: {type: starling}\n"
       "leader: {start: [0, 0, 15], velocity: [6, 5, 1.5]}\n"
       "obstacles:\n";
  for (const auto& o : obstacles) f << o << "\n";
  return file;
}

/// obstacles.csv rows without the id column, sorted: the same rows whatever the ids.
std::vector<std::string> obstacle_rows_without_ids(const std::filesystem::path& file) {
  const auto csv = test::read_csv(file);
  const int id = csv.column("id");
  std::vector<std::string> rows;
  for (const auto& row : csv.rows) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k)
      if (static_cast<int>(k) != id) line += row[k] + ",";
    rows.push_back(line);
  }
  std::sort(rows.begin(), rows.end());
  return rows;
}

TEST(ObstacleOrder, RenumberedObstaclesGiveTheSameRun) {
  std::vector<std::string> reordered = kObstacles;
  std::reverse(reordered.begin(), reordered.end());
  std::rotate(reordered.begin(), reordered.begin() + 2, reordered.end());
  std::filesystem::path out[2];
  for (int k = 0; k < 2; ++k) {
    const auto dir = scratch_dir(k == 0 ? "listed" : "renumbered");
    out[k] = dir / "run";
    const auto r = run_cli({"run", write_scene(dir, k == 0 ? kObstacles : reordered).string(), "--out", out[k].string(),
                            "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  for (const char* f : {"trajectory.csv", "leader.csv", "metrics.csv"})
    EXPECT_EQ(read_text(out[0] / f), read_text(out[1] / f)) << f;
  EXPECT_EQ(obstacle_rows_without_ids(out[0] / "obstacles.csv"), obstacle_rows_without_ids(out[1] / "obstacles.csv"));
  auto summary = [](const std::filesystem::path& dir) { return test::read_json(dir / "summary.json"); };
  EXPECT_EQ(summary(out[0]), summary(out[1]));
  // The scene is not trivial: the swarm met the obstacles and perception tracked them.
  EXPECT_GT(summary(out[0])["perception"]["tracks_confirmed"].get<int>(), 10);
  EXPECT_LT(summary(out[0])["min_obstacle_clearance"]["min"].get<double>(), 10.0);
}

}  // namespace
}  // namespace starling
