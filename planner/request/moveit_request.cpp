#include "planner/request/moveit_request.hpp"

#include <filesystem>

#include "planner/formats/file_formats.hpp"
#include "planner/util/errors.hpp"
#include "planner/util/number_text.hpp"
#include "planner/util/yaml_reader.hpp"

namespace knotspan {

namespace {

void refuse_unless_empty(const YamlField& parent, const char* key, const std::string& why) {
  if (!parent.has(key)) return;
  const YamlField f = parent[key];
  if (f.is_sequence() && f.size() == 0) return;
  if (f.is_map()) {
    for (const std::string& k : f.keys())  // a mapping of lists is empty when every list is (names aside)
      if (f[k].is_sequence() && f[k].size() > 0) f[k].fail(why);
    return;
  }
  f.fail(why);
}

// Which robot joint each name of `names` is: every joint once, no other name.
std::vector<int> joint_order(const YamlField& names, const RobotModel& robot) {
  std::vector<int> order;
  std::vector<bool> named(robot.dof(), false);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string n = names.at(i).as_string();
    const int j = robot.joint_index(n);
    if (j < 0) names.at(i).fail("'" + n + "' is not a joint of robot '" + robot.name + "'");
    if (named[j]) names.at(i).fail("joint '" + n + "' is named twice");
    named[j] = true;
    order.push_back(j);
  }
  for (int j = 0; j < robot.dof(); ++j)
    if (!named[j]) names.fail("does not name joint '" + robot.bodies[j].joint_name + "' of robot '" + robot.name + "'");
  return order;
}

void require_unit_scaling(const YamlField& root, const char* key) {
  if (!root.has(key)) return;
  const double v = root[key].as_number();
  if (v != 0.0 && v != 1.0)
    root[key].fail(number_text(v) + ": scaled limits are not read; scale them in the side file or plan with --limit-scale");
}

}  // namespace

bool is_moveit_motion_plan_request(const std::string& file) { return yaml_mapping_has(file, "goal_constraints", "tasks"); }

TaskSet load_moveit_motion_plan_request(const std::string& file, const RobotModel& robot) {
  const YamlField root = YamlField::load_file(file, formats::moveit_motion_plan_request());
  const int dof = robot.dof();
  require_unit_scaling(root, "max_velocity_scaling_factor");
  require_unit_scaling(root, "max_acceleration_scaling_factor");
  if (root.has("max_cartesian_speed") && root["max_cartesian_speed"].as_number() != 0.0)
    root["max_cartesian_speed"].fail("a Cartesian speed limit is not read: the side file's TCP speed limit applies");
  refuse_unless_empty(root, "path_constraints", "path constraints are not planned");
  refuse_unless_empty(root, "trajectory_constraints", "trajectory constraints are not planned");
  refuse_unless_empty(root, "reference_trajectories", "reference trajectories are not read");

  const YamlField start = root["start_state"];
  if (start.has("is_diff") && start["is_diff"].as_bool())
    start["is_diff"].fail("a diff starts from the robot's current state, which a file does not have: give the whole start");
  refuse_unless_empty(start, "attached_collision_objects", "attached objects are not read: give a tool file (--tool)");
  refuse_unless_empty(start, "multi_dof_joint_state", "the scene places the robot's base, not the request");
  if (!start.has("joint_state")) start.fail("has no joint_state: the start is the robot's joints by name");
  const YamlField js = start["joint_state"];
  const std::vector<int> order = joint_order(js["name"], robot);
  const std::vector<double> position = js["position"].as_numbers();
  if (position.size() != order.size())
    js["position"].fail(std::to_string(position.size()) + " positions for " + std::to_string(order.size()) + " names");
  JointVector q0(dof), qd0 = JointVector::Zero(dof);
  for (std::size_t i = 0; i < order.size(); ++i) q0[order[i]] = position[i];
  if (js.has("velocity") && js["velocity"].size() > 0) {
    const std::vector<double> velocity = js["velocity"].as_numbers();
    if (velocity.size() != order.size())
      js["velocity"].fail(std::to_string(velocity.size()) + " velocities for " + std::to_string(order.size()) + " names (or none)");
    for (std::size_t i = 0; i < order.size(); ++i) qd0[order[i]] = velocity[i];
  }

  const YamlField goals = root["goal_constraints"];
  if (goals.size() != 1)
    goals.fail(std::to_string(goals.size()) + " goal constraints: MoveIt reads them as alternatives; give exactly one");
  const YamlField goal = goals.at(0);
  refuse_unless_empty(goal, "position_constraints", "pose goals are not planned: give the goal as joint_constraints");
  refuse_unless_empty(goal, "orientation_constraints", "pose goals are not planned: give the goal as joint_constraints");
  refuse_unless_empty(goal, "visibility_constraints", "visibility constraints are not planned");
  if (!goal.has("joint_constraints") || goal["joint_constraints"].size() == 0)
    goal.fail("has no joint_constraints: the goal is one position per joint");
  const YamlField jc = goal["joint_constraints"];
  JointVector q1(dof);
  std::vector<bool> named(dof, false);
  for (std::size_t i = 0; i < jc.size(); ++i) {
    const YamlField c = jc.at(i);
    const std::string n = c["joint_name"].as_string();
    const int j = robot.joint_index(n);
    if (j < 0) c["joint_name"].fail("'" + n + "' is not a joint of robot '" + robot.name + "'");
    if (named[j]) c["joint_name"].fail("joint '" + n + "' has two constraints");
    named[j] = true;
    q1[j] = c["position"].as_number();
    for (const char* tol : {"tolerance_above", "tolerance_below"})
      if (c.has(tol) && !(c[tol].as_number() >= 0.0)) c[tol].fail("must not be negative");
  }
  for (int j = 0; j < dof; ++j)
    if (!named[j]) jc.fail("has no constraint for joint '" + robot.bodies[j].joint_name + "' of robot '" + robot.name + "'");

  TaskSet set;
  set.file = file;
  for (int j = 0; j < dof; ++j) set.joints.push_back(robot.bodies[j].joint_name);
  Task task;
  task.name = std::filesystem::path(file).stem().string();
  task.start_name = "start_state";
  task.goal_name = "goal_constraints[0]";
  task.start = BoundaryState::at_rest(q0);
  task.start.qd = qd0;
  task.goal = BoundaryState::at_rest(q1);
  check_state(robot, task.start, file, start.path() + ".joint_state");
  check_state(robot, task.goal, file, jc.path());
  set.tasks.push_back(task);
  return set;
}

}  // namespace knotspan
