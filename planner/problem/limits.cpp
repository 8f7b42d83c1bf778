#include "planner/problem/limits.hpp"

#include <algorithm>
#include <cmath>

#include "planner/robot/dynamics.hpp"

namespace knotspan {

LimitSet true_limits(const RobotModel& robot, double clearance_m) {
  LimitSet t;
  t.q_lower = robot.lower();
  t.q_upper = robot.upper();
  t.qd_max = robot.velocity_limit();
  t.qdd_max = robot.acceleration_limit();
  t.tau_max = robot.effort_limit();
  // Dry friction adds up to coulomb in either direction: the rest of the effort is what RNEA may use.
  for (int j = 0; j < robot.dof(); ++j) t.tau_max[j] -= robot.bodies[j].drive.coulomb_nm;
  if (robot.has_jerk_limits()) t.jerk_max = robot.jerk_limit();
  if (robot.has_torque_rate_limits()) t.tau_rate_max = robot.torque_rate_limit();
  t.tcp_max = robot.tcp_speed_limit;
  t.self_min_m = clearance_m;
  t.external_min_m.fill(clearance_m);
  return t;
}

LimitSet tightened_limits(const RobotModel& robot, const LimitSet& t, double k, const BoundaryState& start,
                          const BoundaryState& goal) {
  const int n = robot.dof();
  LimitSet s = t;
  JointVector tau0(n), tau1(n);
  rnea(robot, start.q.data(), start.qd.data(), start.qdd.data(), tau0.data());
  rnea(robot, goal.q.data(), goal.qd.data(), goal.qdd.data(), tau1.data());
  for (int j = 0; j < n; ++j) {
    s.qd_max[j] = std::max({k * t.qd_max[j], std::abs(start.qd[j]), std::abs(goal.qd[j])});
    s.qdd_max[j] = std::max({k * t.qdd_max[j], std::abs(start.qdd[j]), std::abs(goal.qdd[j])});
    s.tau_max[j] = std::max({k * t.tau_max[j], 1.0001 * std::abs(tau0[j]), 1.0001 * std::abs(tau1[j])});
  }
  for (int j = 0; j < s.jerk_max.size(); ++j) s.jerk_max[j] = k * t.jerk_max[j];
  for (int j = 0; j < s.tau_rate_max.size(); ++j) s.tau_rate_max[j] = k * t.tau_rate_max[j];
  s.tcp_max = k * t.tcp_max;
  return s;
}

}  // namespace knotspan
