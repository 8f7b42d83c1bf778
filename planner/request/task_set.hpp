#pragma once
// Planning tasks: named start and goal states, read from a task file against a robot's joints.
#include <string>
#include <vector>

#include "planner/request/boundary_state.hpp"

namespace knotspan {

struct Task {
  std::string name;
  std::string start_name, goal_name;
  BoundaryState start, goal;
};

struct TaskSet {
  std::string file;
  std::vector<std::string> joints;
  std::vector<Task> tasks;

  /// `joints` must name each of the robot's joints exactly once (in any order; values are reordered). A MoveIt
  /// motion plan request is read as one task (moveit_request.hpp).
  static TaskSet load(const std::string& file, const RobotModel& robot);
};

}  // namespace knotspan
