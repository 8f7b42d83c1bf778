#pragma once
// Planning tasks: a start and a goal state (q, qd, qdd), read from a task file.
#include <string>
#include <vector>

#include "planner/robot/robot_model.hpp"

namespace knotspan {

struct BoundaryState {
  JointVector q, qd, qdd;
  static BoundaryState at_rest(const JointVector& q);
};

struct Task {
  std::string name;
  std::string start_name, goal_name;
  BoundaryState start, goal;
};

struct TaskSet {
  std::string file;
  std::vector<std::string> joints;
  std::vector<Task> tasks;

  // Joint names must match the robot's joints (the file's order may differ; values are reordered).
  static TaskSet load(const std::string& file, const RobotModel& robot);
};

// Checks a state against the robot's limits; throws InputError naming `what` (e.g. "--start") and the joint.
void check_state(const RobotModel& robot, const BoundaryState& s, const std::string& file,
                 const std::string& what);

}  // namespace knotspan
