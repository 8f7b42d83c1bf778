#pragma once
// ROS 2 trajectory_msgs/JointTrajectory as YAML, in the form `ros2 topic echo` prints a message: what MoveIt
// sends to a joint_trajectory_controller, and what knotspan exports for one (`knotspan export --format ros2`).
// The reader's schema is formats::ros_joint_trajectory().
#include <string>
#include <vector>

#include "planner/spline/joint_trajectory.hpp"
#include "planner/spline/sampled_trajectory.hpp"

namespace knotspan {

// The message of `trajectory` sampled at rate_hz (command_times.hpp: from the start state to the goal state
// inclusive), with positions, velocities and accelerations at every point, numbers to their last digit and
// time_from_start to the nanosecond. `joints` names the trajectory's joints in its order; `comment` (one
// line, may be empty) goes first as a YAML comment.
std::string ros_joint_trajectory_text(const JointTrajectory& trajectory, const std::vector<std::string>& joints,
                                      double rate_hz, const std::string& comment);

// Reads a message for a robot with `joints`: joint_names must name each of them once (any order), every
// point gives one position per joint and velocities and accelerations for every joint in every point or in
// none (empty lists), times strictly increase. Throws InputError naming the file and the field
// (`points[3].positions`); the sizes are bounded as a CSV's (kMaxTrajectorySamples, kMaxTrajectoryDuration_s).
SampledTrajectory read_ros_joint_trajectory(const std::string& path, const std::vector<std::string>& joints);

}  // namespace knotspan
