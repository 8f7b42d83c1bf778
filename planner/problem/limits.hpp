#pragma once
// The bounds every constraint row is normalised against (eq. 6 of the paper): the robot's true limits and
// the solver's tightened copy.
#include <array>

#include "planner/request/boundary_state.hpp"
#include "planner/robot/robot_model.hpp"

namespace knotspan {

struct LimitSet {
  JointVector q_lower, q_upper, qd_max, qdd_max, tau_max;
  JointVector jerk_max;  // rad/s^3; empty for a robot without jerk limits (its layout has no jerk rows)
  JointVector tau_rate_max;  // N m/s; empty for a robot without torque-rate limits
  double tcp_max = 0.0;
  double self_min_m = 0.0;                          // required self clearance
  std::array<double, kMaxShapes> external_min_m{};  // required clearance per external shape
};

// The robot's joint, effort and TCP-speed limits, and `clearance_m` required of every clearance row.
LimitSet true_limits(const RobotModel& robot, double clearance_m);

// `scale` x the true velocity, acceleration, jerk, torque and TCP-speed limits, but never tighter than the
// boundary states already need (their velocity and acceleration; their torque with a 1e-4 allowance; a
// boundary state fixes no jerk).
// Position limits and clearances are copied unchanged (the problem fits the clearances to the boundary).
LimitSet tightened_limits(const RobotModel& robot, const LimitSet& true_limits, double scale,
                          const BoundaryState& start, const BoundaryState& goal);

}  // namespace knotspan
