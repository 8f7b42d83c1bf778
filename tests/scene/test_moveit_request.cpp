// MoveIt motion plan requests (planner/request/moveit_request.hpp) read as one task: the start by joint name
// from start_state, the goal from the one goal constraint's joint constraints, whatever order the names come in.
#include <gtest/gtest.h>

#include <fstream>

#include "planner/request/moveit_request.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

TEST(MoveItRequest, TheKitchenTaskWrittenAsARequestIsThatTask) {
  const RobotModel& robot = test::kitchen().robot;
  const std::string file = test::source_path("scenes/moveit/kitchen_task0_request.yaml");
  ASSERT_TRUE(is_moveit_motion_plan_request(file));
  EXPECT_FALSE(is_moveit_motion_plan_request(test::source_path("scenes/kitchen_tasks.yaml")));
  const TaskSet set = TaskSet::load(file, robot);
  ASSERT_EQ(set.tasks.size(), 1u);
  const Task& want = test::kitchen().tasks.tasks[0];
  EXPECT_EQ(set.tasks[0].start.q, want.start.q);
  EXPECT_EQ(set.tasks[0].goal.q, want.goal.q);
  EXPECT_EQ(set.tasks[0].start.qd.norm() + set.tasks[0].start.qdd.norm() + set.tasks[0].goal.qd.norm(), 0.0);
}

TEST(MoveItRequest, JointsArePlacedByNameAndStartVelocitiesAreRead) {
  const RobotModel& robot = test::kitchen().robot;
  const std::string path = test::temp_dir("moveit_request_order") + "/request.yaml";
  std::ofstream(path) << "start_state:\n"
                         "  joint_state:\n"
                         "    name: [wrist_3_joint, elbow_joint, shoulder_pan_joint, wrist_1_joint, shoulder_lift_joint, wrist_2_joint]\n"
                         "    position: [0.6, 0.3, 0.1, 0.4, 0.2, 0.5]\n"
                         "    velocity: [0.06, 0.03, 0.01, 0.04, 0.02, 0.05]\n"
                         "goal_constraints:\n"
                         "- joint_constraints:\n"
                         "  - {joint_name: wrist_2_joint, position: -0.5}\n"
                         "  - {joint_name: shoulder_pan_joint, position: -0.1}\n"
                         "  - {joint_name: wrist_3_joint, position: -0.6}\n"
                         "  - {joint_name: shoulder_lift_joint, position: -0.2}\n"
                         "  - {joint_name: elbow_joint, position: -0.3}\n"
                         "  - {joint_name: wrist_1_joint, position: -0.4}\n";
  const Task t = TaskSet::load(path, robot).tasks.at(0);
  for (int j = 0; j < robot.dof(); ++j) {  // the URDF's order: pan, lift, elbow, wrist 1, 2, 3
    EXPECT_DOUBLE_EQ(t.start.q[j], 0.1 * (j + 1)) << j;
    EXPECT_DOUBLE_EQ(t.start.qd[j], 0.01 * (j + 1)) << j;
    EXPECT_DOUBLE_EQ(t.goal.q[j], -0.1 * (j + 1)) << j;
  }
}

}  // namespace
}  // namespace knotspan
