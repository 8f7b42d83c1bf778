#pragma once
// The joint command stream a position-streaming controller receives: the plan sampled at the controller's
// rate (Franka: 1 kHz), and its velocity, acceleration and jerk as the robot computes them, by backward
// finite differences of consecutive commands (libfranka's rate limiting, include/franka/rate_limiting.h:
// v = (q_k - q_{k-1}) / dt, a = (v_k - v_{k-1}) / dt, jerk = (a_k - a_{k-1}) / dt). A stream that breaks
// the robot's jerk, acceleration or velocity limits there aborts the motion, whatever the spline's own
// derivatives say between the ticks.
//
// The robot stands still before and after a motion: when the trajectory starts (ends) at rest, the stream
// is preceded (followed) by three ticks holding the start (goal), so the first and last differences see
// the step from standing to moving. A trajectory that starts moving (a re-plan from a moving state) is
// differenced from its first tick on: the commands before it belong to another plan.
#include <functional>

#include "planner/robot/robot_model.hpp"
#include "planner/spline/joint_trajectory.hpp"

namespace knotspan {

struct CommandDifference {
  double t = 0.0;    // s, the tick the difference is formed at (trajectory time; < 0 or > T when held)
  int order = 1;     // 1 velocity (rad/s), 2 acceleration (rad/s^2), 3 jerk (rad/s^3)
  JointVector value;
};

// Calls `each` for every difference of every order the stream has, tick by tick. rate_hz in (0, 1e5].
void for_each_command_difference(const JointTrajectory& trajectory, double rate_hz,
                                 const std::function<void(const CommandDifference&)>& each);

}  // namespace knotspan
