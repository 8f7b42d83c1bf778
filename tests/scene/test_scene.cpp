// The kitchen scene and task files: contents, forward-kinematics check of the joint convention, clearances,
// and a named error for each malformed file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planner/world/clearance.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/util/errors.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(KitchenScene, HoldsFourteenBoxesWithProperRotations) {
  const Scene& s = test::kitchen().scene;
  ASSERT_EQ(s.obstacles.size(), 14u);
  for (const Obstacle& o : s.obstacles) {
    EXPECT_EQ(o.kind, ObstacleKind::kBox) << o.name;
    EXPECT_NEAR(o.box.rotation.determinant(), 1.0, 1e-12) << o.name;
    EXPECT_LT((o.box.rotation * o.box.rotation.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12)
        << o.name;
    EXPECT_TRUE((o.box.half_extents.array() > 0).all()) << o.name;
  }
  EXPECT_NEAR(s.base_pose.translation().x(), -0.5, 1e-15);
  EXPECT_NEAR(s.base_pose.linear()(0, 0), -1.0, 1e-15);
  EXPECT_EQ(s.obstacles[s.obstacle_index("counter_body")].name, "counter_body");
}

TEST(KitchenTasks, SixtyFourTasksIndexedEightTimesStartPlusGoal) {
  const TaskSet& t = test::kitchen().tasks;
  ASSERT_EQ(t.tasks.size(), 64u);
  for (int s = 0; s < 8; ++s)
    for (int g = 0; g < 8; ++g) {
      const Task& task = t.tasks[8 * s + g];
      EXPECT_EQ(task.start_name, "start" + std::to_string(s));
      EXPECT_EQ(task.goal_name, "goal" + std::to_string(g));
      EXPECT_EQ(task.start.qd.norm() + task.goal.qdd.norm(), 0.0);
    }
}

TEST(KitchenTasks, ToolPositionsMatchThePublishedTableWithin1mm) {
  // tool0 in the world for the 16 configurations (reference README): checks joint convention and base
  // placement.
  const double table[16][3] = {
      {-0.00681, -0.93042, 0.04909}, {0.09288, -0.54780, 0.19565},   {-0.00671, -0.80966, 0.21076},
      {-0.00733, -0.91520, 0.04869}, {-0.00699, -0.77144, -0.13776}, {-0.00692, -0.50600, -0.13642},
      {0.00533, -0.51316, -0.27457}, {-0.00694, -0.59322, -0.22621}, {0.34535, -0.60748, 0.50612},
      {0.27193, -0.31828, 0.41566},  {0.39058, -0.14674, 0.45079},   {0.15275, -0.45714, 0.95841},
      {0.11607, 0.12423, 1.10102},   {0.15397, -0.17406, 0.97904},   {0.11581, -0.54940, 1.05433},
      {0.11602, -0.84938, 0.93533}};
  const auto& k = test::kitchen();
  for (int i = 0; i < 16; ++i) {
    const Task& task = k.tasks.tasks[i < 8 ? 8 * i : i - 8];
    const JointVector& q = i < 8 ? task.start.q : task.goal.q;
    FrameState fs;
    forward_kinematics(k.robot, q.data(), fs);
    const Eigen::Vector3d p = tcp_position(k.robot, fs);
    EXPECT_LT((p - Eigen::Vector3d(table[i][0], table[i][1], table[i][2])).norm(), 1e-3)
        << "configuration " << i;
  }
}

TEST(KitchenTasks, AllSixteenConfigurationsAreCollisionFree) {
  const auto& k = test::kitchen();
  double worst = 1e9;
  for (int i = 0; i < 16; ++i) {
    const Task& task = k.tasks.tasks[i < 8 ? 8 * i : i - 8];
    const JointVector& q = i < 8 ? task.start.q : task.goal.q;
    ClearanceReport r = clearance(k.robot, k.scene, q.data());
    EXPECT_GT(r.self.distance, 0.0) << i;
    EXPECT_GT(r.min_external, 0.0) << i;
    // The same against FCL.
    ClearanceReport f = clearance(k.robot, k.scene, q.data(), DistanceBackend::kFcl);
    EXPECT_NEAR(f.min_external, r.min_external, 1e-5) << i;
    worst = std::min(worst, std::min(r.self.distance, r.min_external));
  }
  // The reference gives ~1.7 mm for goal1 (capsule wrist_1_cross vs the counter).
  EXPECT_NEAR(worst, 0.0017, 0.0002);
  RecordProperty("min_clearance_m", std::to_string(worst));
  std::printf("minimum clearance over the 16 task configurations: %.4f m\n", worst);
}

// Malformed files: each yields an InputError naming the file and the field.
class BrokenFile : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    std::string dir = test::temp_dir("scene");
    std::string path = dir + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  template <typename F>
  void expect_error(F load, const std::string& part1, const std::string& part2) {
    try {
      load();
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part1), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part2), std::string::npos) << e.what();
    }
  }
  const std::string box = "  - {name: b, type: box, center: [0, 0, 0], half_extents: [1, 1, 1]}\n";
};

TEST_F(BrokenFile, SceneRobotFilesResolveBesideTheSceneAndNeedAUrdf) {
  auto f =
      write("s.yaml",
            "robot:\n  urdf: arm/r.urdf\n  side: arm/r.side.yaml\n  srdf: /abs/r.srdf\nobstacles:\n" + box);
  const Scene s = Scene::load(f);
  const std::string dir = std::filesystem::path(f).parent_path().string();
  EXPECT_EQ(s.robot_urdf, dir + "/arm/r.urdf");
  EXPECT_EQ(s.robot_side, dir + "/arm/r.side.yaml");
  EXPECT_EQ(s.robot_srdf, "/abs/r.srdf");
  EXPECT_TRUE(test::kitchen().scene.robot_urdf.empty());  // the kitchen is robot-agnostic
  auto g = write("s.yaml", "robot:\n  side: r.side.yaml\nobstacles:\n" + box);
  expect_error([&] { Scene::load(g); }, "robot.side", "needs robot.urdf beside it");
}
TEST_F(BrokenFile, SceneToolResolvesBesideTheSceneWithOrWithoutARobot) {
  auto f = write("s.yaml", "robot:\n  tool: tools/g.yaml\nobstacles:\n" + box);
  const Scene s = Scene::load(f);
  EXPECT_EQ(s.robot_tool, std::filesystem::path(f).parent_path().string() + "/tools/g.yaml");
  EXPECT_TRUE(s.robot_urdf.empty());  // a tool fits any arm: no robot.urdf needed
  EXPECT_TRUE(test::kitchen().scene.robot_tool.empty());
  auto g = write("s.yaml", "robot:\n  tool: ''\nobstacles:\n" + box);
  expect_error([&] { Scene::load(g); }, "robot.tool", "must not be empty");
}
TEST_F(BrokenFile, SceneRobotBlockRefusesUnknownFields) {
  auto f = write("s.yaml", "robot:\n  tools: g.yaml\nobstacles:\n" + box);
  expect_error([&] { Scene::load(f); }, "robot.tools", "unknown key 'tools' (did you mean 'tool'?)");
}
TEST_F(BrokenFile, MissingScene) {
  expect_error([] { Scene::load("/nonexistent/scene.yaml"); }, "/nonexistent/scene.yaml", "cannot open");
}
TEST_F(BrokenFile, SceneSyntaxError) {
  auto f = write("s.yaml", "obstacles: [\n");
  expect_error([&] { Scene::load(f); }, "s.yaml", "malformed YAML");
}
TEST_F(BrokenFile, SceneMissingObstacles) {
  auto f = write("s.yaml", "name: x\n");
  expect_error([&] { Scene::load(f); }, "obstacles", "missing required field");
}
TEST_F(BrokenFile, NegativeBoxSize) {
  auto f =
      write("s.yaml", "obstacles:\n  - {name: b, type: box, center: [0, 0, 0], half_extents: [1, -1, 1]}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].half_extents", "negative");
}
TEST_F(BrokenFile, NegativeSphereRadius) {
  auto f = write("s.yaml", "obstacles:\n  - {name: s, type: sphere, center: [0, 0, 0], radius: -0.1}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].radius", "negative");
}
TEST_F(BrokenFile, UnknownObstacleType) {
  auto f = write("s.yaml", "obstacles:\n  - {name: s, type: cone, center: [0, 0, 0]}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].type", "unknown obstacle type 'cone'");
}
TEST_F(BrokenFile, NonUnitQuaternion) {
  auto f = write("s.yaml",
                 "obstacles:\n  - {name: b, type: box, center: [0, 0, 0], half_extents: [1, 1, 1], "
                 "rotation: {quaternion: [1, 0.5, 0, 0]}}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].rotation.quaternion", "not of unit length");
}
TEST_F(BrokenFile, ReflectionIsNotARotation) {
  auto f = write("s.yaml",
                 "obstacles:\n  - {name: b, type: box, center: [0, 0, 0], half_extents: [1, 1, 1], "
                 "rotation: [[-1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].rotation", "not a proper rotation");
}
TEST_F(BrokenFile, WrongVectorLength) {
  auto f = write("s.yaml", "obstacles:\n  - {name: b, type: box, center: [0, 0], half_extents: [1, 1, 1]}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].center", "expected 3 numbers");
}
TEST_F(BrokenFile, DuplicateObstacleName) {
  auto f = write("s.yaml", "obstacles:\n" + box + box);
  expect_error([&] { Scene::load(f); }, "obstacles[1].name", "duplicate");
}
TEST_F(BrokenFile, TaskWithWrongJointCount) {
  auto f = write("t.yaml",
                 "joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, "
                 "wrist_2_joint, wrist_3_joint]\n"
                 "tasks:\n  - {start: [0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "tasks[0].start",
               "expected 6 joint values, got 5");
}
TEST_F(BrokenFile, TaskOutsideJointLimits) {
  auto f = write("t.yaml",
                 "joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, "
                 "wrist_2_joint, wrist_3_joint]\n"
                 "tasks:\n  - {start: [0, 0, 4, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "tasks[0].start",
               "position of elbow_joint = 4");
}
TEST_F(BrokenFile, TaskVelocityAboveLimit) {
  auto f = write(
      "t.yaml",
      "joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, "
      "wrist_3_joint]\n"
      "tasks:\n  - {start: {q: [0, 0, 0, 0, 0, 0], qd: [0, 0, 0, 0, 9, 0]}, goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "tasks[0].start",
               "velocity of wrist_2_joint = 9");
}
TEST_F(BrokenFile, TaskNaN) {
  auto f = write("t.yaml",
                 "joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, "
                 "wrist_2_joint, wrist_3_joint]\n"
                 "tasks:\n  - {start: [0, .nan, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "tasks[0].start[1]", "finite");
}
TEST_F(BrokenFile, TaskUnknownState) {
  auto f = write("t.yaml",
                 "joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, "
                 "wrist_2_joint, wrist_3_joint]\n"
                 "tasks:\n  - {start: nowhere, goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "tasks[0].start", "unknown state 'nowhere'");
}
TEST_F(BrokenFile, TaskUnknownJoint) {
  auto f = write(
      "t.yaml",
      "joints: [shoulder_pan_joint, shoulder_lift_joint, knee, wrist_1_joint, wrist_2_joint, wrist_3_joint]\n"
      "tasks:\n  - {start: [0, 0, 0, 0, 0, 0], goal: [0, 0, 0, 0, 0, 0]}\n");
  expect_error([&] { TaskSet::load(f, test::kitchen().robot); }, "joints[2]", "'knee' is not a joint");
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

class CylinderScene : public BrokenFile {};

TEST_F(CylinderScene, ReadsAxisOrRotationRadiusAndLength) {
  auto f = write(
      "c.yaml",
      "obstacles:\n"
      "  - {name: can, type: cylinder, center: [1, 2, 3], axis: [0, 0, 2], radius: 0.04, length: 0.12}\n"
      "  - {name: pipe, type: cylinder, center: [0, 0, 1], radius: 0.1, length: 1.0,\n"
      "     rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]}\n");
  const Scene s = Scene::load(f);
  ASSERT_EQ(s.obstacles.size(), 2u);
  const Cylinder& can = s.obstacles[0].cylinder;
  EXPECT_EQ(s.obstacles[0].kind, ObstacleKind::kCylinder);
  EXPECT_EQ(std::string(kind_name(s.obstacles[0].kind)), "cylinder");
  EXPECT_LT((can.axis - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(can.half_length, 0.06);
  EXPECT_DOUBLE_EQ(can.radius, 0.04);
  // The rotation's third column is the axis: here the world -y.
  EXPECT_LT((s.obstacles[1].cylinder.axis - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_NEAR(s.obstacles[1].bound_radius, std::hypot(0.1, 0.5), 1e-15);
}
TEST_F(CylinderScene, NeedsExactlyOneOfAxisAndRotation) {
  auto f =
      write("c.yaml", "obstacles:\n  - {name: c, type: cylinder, center: [0, 0, 0], radius: 1, length: 1}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0]", "exactly one of 'axis' and 'rotation'");
}
TEST_F(CylinderScene, RejectsZeroAxisAndNegativeSizes) {
  auto f = write("c.yaml",
                 "obstacles:\n  - {name: c, type: cylinder, center: [0, 0, 0], axis: [0, 0, 0], radius: 1, "
                 "length: 1}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].axis", "must not be zero");
  f = write("c.yaml",
            "obstacles:\n  - {name: c, type: cylinder, center: [0, 0, 0], axis: [0, 0, 1], radius: 1, "
            "length: -1}\n");
  expect_error([&] { Scene::load(f); }, "obstacles[0].length", "negative");
}

}  // namespace
}  // namespace knotspan
