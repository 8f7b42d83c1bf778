#pragma once
// A lower bound on the duration of ANY motion between a problem's boundary states within its true limits,
// so T / T_lb says how far a plan can be from time-optimal at most (docs/status.md says why each is a bound):
// - per joint, the minimum time to cover its displacement |q_goal - q_start| under its velocity,
//   acceleration and (when the robot has them) jerk limits. Closed form when the joint starts and ends at
//   rest (zero velocity and acceleration): the bang-bang, trapezoid or jerk-limited S-curve minimum time.
//   Otherwise only |displacement| / velocity limit (the joint cannot move faster than that on average);
// - the TCP's straight-line distance between the two boundary poses over the TCP speed limit (no path is
//   shorter than the straight line);
// - the largest of these.
#include <string>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"

namespace knotspan {

struct DurationBound {
  double lower_s = 0.0;         // T_lb: the largest of the bounds below
  std::string binding;          // which gave it, e.g. "joint[shoulder_pan_joint]" or "tcp"
  std::vector<double> joint_s;  // per joint
  double tcp_s = 0.0;
};

// Minimum time of a rest-to-rest motion over `distance` (>= 0) with |v| <= v_max, |a| <= a_max and, when
// j_max > 0, |jerk| <= j_max; j_max <= 0: no jerk limit (a trapezoid or a bang-bang profile).
double rest_to_rest_min_time_s(double distance, double v_max, double a_max, double j_max);

DurationBound duration_lower_bound(const TrajectoryProblem& problem);

}  // namespace knotspan
