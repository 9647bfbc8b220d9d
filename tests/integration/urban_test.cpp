// scenarios/urban.yaml (OBJ buildings, ground) runs to completion with each
// controller, and its run directory carries the meshes for render and view.

#include <gtest/gtest.h>

#include "support/test_support.hpp"

namespace starling {
namespace {

TEST(Urban, RunsWithEachController) {
  for (const std::string controller : {"starling", "olfati_saber"}) {
    const auto out = test::scratch_dir("urban_" + controller);
    const auto r = test::run_cli({"run", test::source_path("scenarios/urban.yaml").string(), "--out", out.string(),
                                  "--force", "--set", "controller.type=" + controller});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto summary = test::read_json(out / "summary.json");
    EXPECT_EQ(summary["status"], "complete") << controller;
    EXPECT_EQ(summary["obstacle_count"], 8) << controller;
    EXPECT_GE(summary["safety"]["min"].get<double>(), 0.0) << controller;
    // The copied scenario names the OBJ files by absolute paths and keeps the ground.
    const std::string copied = test::read_text(out / "scenario.yaml");
    EXPECT_NE(copied.find("assets/buildings/tower.obj"), std::string::npos) << controller;
    EXPECT_NE(copied.find("ground:"), std::string::npos) << controller;
  }
}

}  // namespace
}  // namespace starling
