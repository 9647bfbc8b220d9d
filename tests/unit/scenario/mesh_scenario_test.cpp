// `shape: mesh` and `ground` in a scenario file: the OBJ is found relative to
// the scenario's folder, its errors carry the key's file:line:col and the OBJ's
// path, and the resolved scenario reads back to the same obstacles.

#include <gtest/gtest.h>

#include <fstream>

#include "starling/common/errors.hpp"
#include "starling/scenario/load_scenario.hpp"
#include "support/test_support.hpp"

namespace starling {
namespace {

std::filesystem::path write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

const std::string kBox =
    "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nv -1 -1 2\nv 1 -1 2\nv 1 1 2\nv -1 1 2\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::filesystem::path scene(const std::filesystem::path& dir, const std::string& obj) {
  return write(dir / "scene.yaml",
               "name: meshes\nduration: 1\nleader: {start: [0, 0, 20], velocity: [5, 0, 0]}\n"
               "swarm: {count: 2, init: {h: [15, 25]}}\nground: {height: 0}\nobstacles:\n"
               "  - {shape: mesh, file: " + obj + ", position: [50, 0, 0], yaw: 0.5, scale: 3}\n");
}

std::string error_of(const std::filesystem::path& file) {
  try {
    load_scenario(file.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MeshScenario, LoadsRelativeToTheScenarioAndReadsBack) {
  const auto dir = test::scratch_dir("mesh_scenario");
  std::filesystem::create_directories(dir / "meshes");
  write(dir / "meshes" / "box.obj", kBox);
  const Scenario s = load_scenario(scene(dir, "meshes/box.obj").string());
  ASSERT_EQ(s.obstacles.size(), 1u);
  const ObstacleSpec& o = s.obstacles[0];
  ASSERT_EQ(o.shape, ShapeType::mesh);
  EXPECT_EQ(o.mesh->triangle_count(), 12);
  EXPECT_NEAR(o.mesh->hi.z(), 6.0, 1e-12);  // scaled by 3
  ASSERT_TRUE(s.ground_height);
  EXPECT_EQ(*s.ground_height, 0.0);
  // The resolved scenario names the OBJ by an absolute path: it reads back from anywhere.
  const auto copy = write(test::scratch_dir("mesh_scenario_copy") / "copy.yaml", scenario_to_yaml(s));
  const Scenario back = load_scenario(copy.string());
  ASSERT_EQ(back.obstacles.size(), 1u);
  EXPECT_EQ(back.obstacles[0].mesh->vertices, o.mesh->vertices);
  EXPECT_EQ(back.ground_height, s.ground_height);
}

TEST(MeshScenario, ObjErrorsCarryTheKeyAndTheObjPath) {
  const auto dir = test::scratch_dir("mesh_scenario_bad");
  const auto bad = write(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 x\n");
  const std::string msg = error_of(scene(dir, "bad.obj"));
  EXPECT_NE(msg.find((dir / "scene.yaml").string() + ":7:"), std::string::npos) << msg;  // file:line:col of the key
  EXPECT_NE(msg.find("obstacles.0.file: "), std::string::npos) << msg;
  EXPECT_NE(msg.find(bad.string() + ": malformed OBJ"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 5"), std::string::npos) << msg;

  write(dir / "empty.obj", "v 0 0 0\n");
  const std::string empty = error_of(scene(dir, "empty.obj"));
  EXPECT_NE(empty.find("no faces"), std::string::npos) << empty;
  const std::string missing = error_of(scene(dir, "gone.obj"));
  EXPECT_NE(missing.find((dir / "gone.obj").string() + ": OBJ file not found"), std::string::npos) << missing;
}

}  // namespace
}  // namespace starling
