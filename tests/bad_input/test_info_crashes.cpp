// Class of defect: `info` dereferenced a nearest obstacle or shape that does not exist and crashed (a scene
// with `obstacles: []`, a robot whose every shape is self_only). The rule: a clearance description says when
// there is nothing to measure instead of naming a shape or obstacle (planner/world/clearance_text.hpp);
// fuzz_info runs the whole info path, these two seeds included.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "cli/cli_support.hpp"

namespace knotspan {
namespace {

TEST(BadInputInfoCrashes, ASceneWithoutObstaclesHasNoNearestObstacle) {
  const std::string dir = test::temp_dir("info_empty");
  std::ofstream(dir + "/empty.yaml") << "obstacles: []\n";
  const test::CliResult r = test::run_knotspan("info --scene " + dir + "/empty.yaml");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("start  tcp"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nearest obstacle: none in the scene; self "), std::string::npos) << r.out;
}

TEST(BadInputInfoCrashes, ARobotWithoutAShapeCheckedAgainstTheSceneSaysSo) {
  const std::string dir = test::model_copies("info_self_only");
  // Every capsule self_only: nothing is checked against the kitchen.
  std::string side = test::read_text(dir + "/ur5e.collision.yaml");
  side = std::regex_replace(side, std::regex(R"(radius: (0\.[0-9]+)\})"), "radius: $1, self_only: true}");
  std::ofstream(dir + "/ur5e.collision.yaml") << side;
  const test::CliResult r = test::run_knotspan("info --robot " + dir + "/ur5e.urdf");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("(0 vs scene)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nearest obstacle: no shape is checked against the scene (all self_only)"),
            std::string::npos)
      << r.out;
}

}  // namespace
}  // namespace knotspan
