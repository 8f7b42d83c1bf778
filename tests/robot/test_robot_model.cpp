// Loading the robot: structure from the files, and a named error for every malformed input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "planner/robot/robot_model.hpp"
#include "planner/util/errors.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& f) {
  std::ifstream in(f);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write(const std::string& f, const std::string& text) {
  std::ofstream(f) << text;
}

TEST(RobotModel, LoadsTheUr5eFromItsThreeFiles) {
  RobotModel r = RobotModel::load(test::source_path("models/ur5e.urdf"));
  EXPECT_EQ(r.dof(), 6);
  EXPECT_EQ(r.joint_names(),
            (std::vector<std::string>{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                      "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"}));
  EXPECT_DOUBLE_EQ(r.bodies[2].limits.upper, M_PI);
  EXPECT_DOUBLE_EQ(r.bodies[0].limits.upper, 2 * M_PI);
  EXPECT_DOUBLE_EQ(r.bodies[3].limits.effort, 28.0);
  EXPECT_DOUBLE_EQ(r.bodies[5].limits.acceleration, 13.96);
  EXPECT_DOUBLE_EQ(r.tcp_speed_limit, 1.0);
  EXPECT_EQ(r.shapes.size(), 8u);
  EXPECT_EQ(r.external_shapes.size(), 7u);  // the base sphere is self-only
  // Wrist_3 lumps the flange and tool0 (massless), so its mass is the URDF's.
  EXPECT_DOUBLE_EQ(r.bodies[5].mass, 0.1879);
}

TEST(RobotModel, SelfPairsCoverThePapersModel) {
  RobotModel r = RobotModel::load(test::source_path("models/ur5e.urdf"));
  auto has = [&](const std::string& a, const std::string& b) {
    for (auto [i, j] : r.self_pairs) {
      const std::string &x = r.shapes[i].name, &y = r.shapes[j].name;
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
    return false;
  };
  // Paper's pairs by capsule index: (0,3) (0,4) (0,5) (0,6) (1,4) (1,5) (1,6) (3,6), base vs 3,4,5,6.
  const char* names[] = {"shoulder",      "upper_arm",     "elbow",  "forearm",
                         "wrist_1_axial", "wrist_1_cross", "wrist_3"};
  for (auto [a, b] :
       std::vector<std::pair<int, int>>{{0, 3}, {0, 4}, {0, 5}, {0, 6}, {1, 4}, {1, 5}, {1, 6}, {3, 6}})
    EXPECT_TRUE(has(names[a], names[b])) << names[a] << " - " << names[b];
  for (int c : {3, 4, 5, 6}) EXPECT_TRUE(has("base", names[c])) << "base - " << names[c];
  // Adjacent links never: the SRDF disables them.
  EXPECT_FALSE(has("upper_arm", "forearm"));
  EXPECT_FALSE(has("shoulder", "upper_arm"));
}

// Each malformed input: copy the model folder, break one thing, expect an InputError naming file and field.
class BrokenRobot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir("robot");
    for (const char* f : {"ur5e.urdf", "ur5e.srdf", "ur5e.collision.yaml"})
      fs::copy_file(test::source_path(std::string("models/") + f), dir_ + "/" + f);
  }
  void replace(const std::string& file, const std::string& from, const std::string& to) {
    std::string text = read(dir_ + "/" + file);
    auto pos = text.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    text.replace(pos, from.size(), to);
    write(dir_ + "/" + file, text);
  }
  void expect_error(const std::string& file_part, const std::string& message_part) {
    try {
      RobotModel::load(dir_ + "/ur5e.urdf");
      FAIL() << "no error; expected one mentioning " << message_part;
    } catch (const InputError& e) {
      std::string m = e.what();
      EXPECT_NE(m.find(file_part), std::string::npos) << m;
      EXPECT_NE(m.find(message_part), std::string::npos) << m;
    }
  }
  std::string dir_;
};

TEST_F(BrokenRobot, MissingUrdf) {
  fs::remove(dir_ + "/ur5e.urdf");
  expect_error("ur5e.urdf", "cannot open");
}
TEST_F(BrokenRobot, MalformedUrdf) {
  replace("ur5e.urdf", "</robot>", "");
  expect_error("ur5e.urdf", "malformed URDF");
}
TEST_F(BrokenRobot, MissingSideFile) {
  fs::remove(dir_ + "/ur5e.collision.yaml");
  expect_error("ur5e.collision.yaml", "cannot open");
}
TEST_F(BrokenRobot, MalformedSideFileYaml) {
  replace("ur5e.collision.yaml", "capsules:", "capsules: [unclosed");
  expect_error("ur5e.collision.yaml", "malformed YAML");
}
TEST_F(BrokenRobot, UnknownCapsuleLink) {
  replace("ur5e.collision.yaml", "link: wrist_3_link,", "link: wrist_9_link,");
  expect_error("capsules[6].link", "unknown link 'wrist_9_link'");
}
TEST_F(BrokenRobot, NegativeCapsuleRadius) {
  replace("ur5e.collision.yaml", "radius: 0.038", "radius: -0.038");
  expect_error("capsules[6].radius", "must not be negative");
}
TEST_F(BrokenRobot, NegativeBoxHalfExtent) {
  replace("ur5e.collision.yaml", "capsules:",
          "boxes:\n  - {name: plate, link: forearm_link, center: [0, 0, 0.1], half_extents: [0.02, 0.02, -0.01]}\n"
          "capsules:");
  expect_error("ur5e.collision.yaml", "boxes[0].half_extents: every half extent must be positive");
}
TEST_F(BrokenRobot, BoxOnAnUnknownLink) {
  replace("ur5e.collision.yaml", "capsules:",
          "boxes:\n  - {name: plate, link: forearm_9, center: [0, 0, 0.1], half_extents: [0.02, 0.02, 0.01]}\n"
          "capsules:");
  expect_error("boxes[0].link", "unknown link 'forearm_9'");
}
TEST_F(BrokenRobot, NonNumericTcpSpeed) {
  replace("ur5e.collision.yaml", "speed_limit: 1.0", "speed_limit: fast");
  expect_error("tcp.speed_limit", "expected a number, got 'fast'");
}
TEST_F(BrokenRobot, UnknownTipLink) {
  replace("ur5e.collision.yaml", "tip_link: tool0", "tip_link: tool7");
  expect_error("tip_link", "unknown link 'tool7'");
}
TEST_F(BrokenRobot, MissingAccelerationLimits) {
  replace("ur5e.collision.yaml", "default: 13.96", "wrist_1_joint: 10");
  expect_error("acceleration_limits", "no limit for joint 'shoulder_pan_joint'");
}
// Jerk limits follow the acceleration limits' rules: every joint (or a default), positive, known joints.
TEST_F(BrokenRobot, JerkLimitsMissingAJoint) {
  replace("ur5e.collision.yaml", "capsules:", "jerk_limits: {wrist_1_joint: 100}\ncapsules:");
  expect_error("jerk_limits", "no limit for joint 'shoulder_pan_joint'");
}
TEST_F(BrokenRobot, NonPositiveJerkLimit) {
  replace("ur5e.collision.yaml", "capsules:", "jerk_limits: {default: 100, elbow_joint: 0}\ncapsules:");
  expect_error("jerk_limits.elbow_joint", "must be positive");
}
TEST_F(BrokenRobot, JerkLimitOfAnUnknownJoint) {
  replace("ur5e.collision.yaml", "capsules:", "jerk_limits: {default: 100, elbow_9: 50}\ncapsules:");
  expect_error("jerk_limits.elbow_9", "unknown joint 'elbow_9'");
}
TEST_F(BrokenRobot, SrdfNamesUnknownLink) {
  replace("ur5e.srdf", "link2=\"wrist_3_link\" reason=\"Adjacent\"",
          "link2=\"wrist_4_link\" reason=\"Adjacent\"");
  expect_error("ur5e.srdf", "unknown link 'wrist_4_link'");
}
TEST_F(BrokenRobot, MalformedSrdf) {
  replace("ur5e.srdf", "</robot>", "<robot>");
  expect_error("ur5e.srdf", "malformed XML");
}
TEST_F(BrokenRobot, PrismaticJointIsRejectedByName) {
  replace("ur5e.urdf", "name=\"elbow_joint\" type=\"revolute\"", "name=\"elbow_joint\" type=\"prismatic\"");
  expect_error("joint 'elbow_joint'", "not supported");
}

}  // namespace
}  // namespace knotspan
