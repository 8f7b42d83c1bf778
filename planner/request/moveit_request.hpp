#pragma once
// A MoveIt motion plan request (moveit_msgs/MotionPlanRequest as YAML, as `ros2 topic echo` prints it) read as a
// task set of one task: the start from start_state.joint_state (every joint of the robot once, by name; at rest
// unless velocities are given), the goal from the one goal constraint's joint_constraints (every joint once).
// What would change the motion and is not planned is refused by its field: pose goals (position and orientation
// constraints), visibility, path and trajectory constraints, reference trajectories, a start that is a diff of
// the robot's current state, attached objects, a placed base, velocity or acceleration scaling other than 1
// (or MoveIt's 0, its default) and a Cartesian speed limit. Tolerances must be >= 0 and are met exactly (the
// plan ends at the position); the planner id, attempts and planning time are not read.
#include <string>

#include "planner/request/task_set.hpp"

namespace knotspan {

/// Whether `file` is a motion plan request: a YAML mapping with the key `goal_constraints`.
bool is_moveit_motion_plan_request(const std::string& file);

/// Throws InputError naming the file and field.
TaskSet load_moveit_motion_plan_request(const std::string& file, const RobotModel& robot);

}  // namespace knotspan
