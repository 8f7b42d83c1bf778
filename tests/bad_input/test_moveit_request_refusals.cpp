// Class of defect: a motion plan request whose goal or constraints knotspan does not plan (a pose goal, path
// constraints, alternatives, scaled limits, a partial or repeated joint list, a diff of a state it cannot see)
// would be planned as some other motion. The rule: each is refused by its field, one line, exit 2.
#include <gtest/gtest.h>

#include <fstream>

#include "cli/cli_support.hpp"
#include "planner/request/task_set.hpp"
#include "support/input_error_message.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

using test::message_of;

std::string request_text() { return test::read_text(test::source_path("scenes/moveit/kitchen_task0_request.yaml")); }

// Kitchen task 0's request with one edit; the error of reading it.
std::string refusal_of(const std::string& tag, const std::string& from, const std::string& to) {
  const std::string path = test::temp_dir("moveit_request_" + tag) + "/request.yaml";
  std::ofstream(path) << request_text();
  test::edit_file(path, from, to);
  return message_of([&] { TaskSet::load(path, test::kitchen().robot); });
}

TEST(BadInputMoveItRequestRefusals, EveryPartKnotspanDoesNotPlanIsRefusedByItsField) {
  struct Case {
    const char *tag, *from, *to, *field, *says;
  };
  const char* pose_goal =
      "  position_constraints:\n  - {link_name: tool0, target_point_offset: {x: 0, y: 0, z: 0}}\n";
  const Case cases[] = {
      {"pose", "  position_constraints: []\n", pose_goal, "goal_constraints[0].position_constraints",
       "pose goals are not planned"},
      {"two_goals", "  visibility_constraints: []\npath", "  visibility_constraints: []\n- {name: other}\npath",
       "goal_constraints", "2 goal constraints"},
      {"missing", "  - {joint_name: wrist_3_joint, position: -3.17328, tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}\n",
       "", "goal_constraints[0].joint_constraints", "no constraint for joint 'wrist_3_joint'"},
      {"unknown", "joint_name: wrist_3_joint", "joint_name: finger_joint", "goal_constraints[0].joint_constraints[5].joint_name",
       "'finger_joint' is not a joint"},
      {"twice", "joint_name: wrist_3_joint", "joint_name: wrist_2_joint", "goal_constraints[0].joint_constraints[5].joint_name",
       "two constraints"},
      {"tolerance", "tolerance_above: 0.0001, tolerance_below: 0.0001, weight: 1.0}\n  - {joint_name: shoulder_lift",
       "tolerance_above: -0.1, tolerance_below: 0.0001, weight: 1.0}\n  - {joint_name: shoulder_lift",
       "goal_constraints[0].joint_constraints[0].tolerance_above", "must not be negative"},
      {"diff", "  is_diff: false\n", "  is_diff: true\n", "start_state.is_diff", "a diff starts from the robot's current state"},
      {"scaling", "max_velocity_scaling_factor: 1.0", "max_velocity_scaling_factor: 0.5", "max_velocity_scaling_factor",
       "scaled limits are not read"},
      {"path", "path_constraints: {name: '', joint_constraints: []",
       "path_constraints: {name: '', joint_constraints: [{joint_name: elbow_joint, position: 0}]",
       "path_constraints.joint_constraints", "path constraints are not planned"},
      {"positions", "position: [1.94822, 0.473555, -0.0255247, -0.448375, 0.370356, -3.12883]",
       "position: [1.94822, 0.473555]", "start_state.joint_state.position", "2 positions for 6 names"},
      {"start_joint", "name: [shoulder_pan_joint, shoulder_lift_joint", "name: [shoulder_pan_joint, shoulder_pan_joint",
       "start_state.joint_state.name[1]", "named twice"},
      {"cartesian", "max_cartesian_speed: 0.0", "max_cartesian_speed: 0.2", "max_cartesian_speed", "not read"},
  };
  for (const Case& c : cases) {
    const std::string m = refusal_of(c.tag, c.from, c.to);
    EXPECT_NE(m.find(std::string(c.field) + ":"), std::string::npos) << c.tag << ": " << m;
    EXPECT_NE(m.find(c.says), std::string::npos) << c.tag << ": " << m;
    EXPECT_NE(m.find("request.yaml"), std::string::npos) << c.tag << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << c.tag << ": " << m;
  }
}

TEST(BadInputMoveItRequestRefusals, TheCliRefusesAPoseGoalWithExitTwo) {
  const std::string dir = test::temp_dir("moveit_request_cli");
  std::string text = request_text();
  text.replace(text.find("  position_constraints: []\n"), 27,
               "  position_constraints:\n  - {link_name: tool0}\n");
  std::ofstream(dir + "/pose.yaml") << text;
  const test::CliResult r = test::run_knotspan("plan --tasks " + dir + "/pose.yaml --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("pose goals are not planned"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out/trajectory.json"));
}

}  // namespace
}  // namespace knotspan
