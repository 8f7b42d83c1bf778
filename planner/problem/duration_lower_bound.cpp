#include "planner/problem/duration_lower_bound.hpp"

#include <algorithm>
#include <cmath>

#include "planner/robot/kinematics.hpp"

namespace knotspan {

namespace {

// Time and distance of a symmetric jerk-limited ramp from rest to the cruise speed v (and back to zero
// acceleration): with a constant-acceleration phase when v >= a^2 / j, else a triangular acceleration.
double ramp_time_s(double v, double a, double j) { return v >= a * a / j ? v / a + a / j : 2.0 * std::sqrt(v / j); }
double ramp_distance(double v, double a, double j) { return 0.5 * v * ramp_time_s(v, a, j); }

}  // namespace

double rest_to_rest_min_time_s(double d, double v, double a, double j) {
  if (!(d > 0.0)) return 0.0;
  if (!(j > 0.0) || !std::isfinite(j)) {
    if (d >= v * v / a) return d / v + v / a;  // trapezoid: accelerate, cruise at v, brake
    return 2.0 * std::sqrt(d / a);             // bang-bang: v is never reached
  }
  if (2.0 * ramp_distance(v, a, j) <= d) return 2.0 * ramp_time_s(v, a, j) + (d - 2.0 * ramp_distance(v, a, j)) / v;
  // v is not reached: the peak speed vp whose two ramps cover d exactly.
  double vp = (-a * a / j + std::sqrt(a * a * a * a / (j * j) + 4.0 * d * a)) / 2.0;  // vp >= a^2/j branch
  if (vp < a * a / j) vp = std::cbrt(d * d * j / 4.0);                                 // vp^(3/2)/sqrt(j) = d/2
  return 2.0 * ramp_time_s(vp, a, j);
}

DurationBound duration_lower_bound(const TrajectoryProblem& problem) {
  const LimitSet& lim = problem.true_limits();
  const BoundaryState &s = problem.start(), &g = problem.goal();
  const int n = problem.dof();
  DurationBound b;
  b.joint_s.resize(n);
  for (int j = 0; j < n; ++j) {
    const double d = std::abs(g.q[j] - s.q[j]);
    const bool rest = s.qd[j] == 0.0 && s.qdd[j] == 0.0 && g.qd[j] == 0.0 && g.qdd[j] == 0.0;
    const double jerk = lim.jerk_max.size() > j ? lim.jerk_max[j] : 0.0;
    b.joint_s[j] = rest ? rest_to_rest_min_time_s(d, lim.qd_max[j], lim.qdd_max[j], jerk) : d / lim.qd_max[j];
    if (b.joint_s[j] > b.lower_s) {
      b.lower_s = b.joint_s[j];
      b.binding = "joint[" + problem.robot().bodies[j].joint_name + "]";
    }
  }
  FrameState f0, f1;
  forward_kinematics(problem.robot(), s.q.data(), f0);
  forward_kinematics(problem.robot(), g.q.data(), f1);
  const double dist = (tcp_position(problem.robot(), f1) - tcp_position(problem.robot(), f0)).norm();
  b.tcp_s = lim.tcp_max > 0.0 ? dist / lim.tcp_max : 0.0;
  if (b.tcp_s > b.lower_s) {
    b.lower_s = b.tcp_s;
    b.binding = "tcp";
  }
  return b;
}

}  // namespace knotspan
