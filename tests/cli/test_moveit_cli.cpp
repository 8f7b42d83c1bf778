// MoveIt's files through the CLI: the kitchen's planning scene and task 0's motion plan request plan the same
// motion as the kitchen scene and task file do, and the trajectory records the files it came from.
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace knotspan::test {
namespace {

TEST(MoveItCli, ThePlanningSceneAndRequestPlanTheKitchensTask) {
  const std::string dir = temp_dir("cli_moveit");
  ASSERT_EQ(run_knotspan("plan --task 0 --out " + dir + "/kitchen").code, 0);
  const CliResult r = run_knotspan("plan --scene " + source_path("scenes/moveit/kitchen_planning_scene.yaml") +
                                   " --tasks " + source_path("scenes/moveit/kitchen_task0_request.yaml") +
                                   " --out " + dir + "/moveit");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json a = read_json(dir + "/kitchen/trajectory.json");
  const nlohmann::json b = read_json(dir + "/moveit/trajectory.json");
  EXPECT_NEAR(b["duration_s"].get<double>(), a["duration_s"].get<double>(), 1e-6 * a["duration_s"].get<double>());
  EXPECT_NE(b["scene"]["path"].get<std::string>().find("kitchen_planning_scene.yaml"), std::string::npos);
  EXPECT_EQ(b["boundary"]["start"]["q"], a["boundary"]["start"]["q"]);
  EXPECT_EQ(b["boundary"]["goal"]["q"], a["boundary"]["goal"]["q"]);
}

}  // namespace
}  // namespace knotspan::test
