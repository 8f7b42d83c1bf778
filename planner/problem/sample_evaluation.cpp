#include "planner/problem/sample_evaluation.hpp"

#include <cmath>

#include "planner/robot/dynamics.hpp"

namespace knotspan {

namespace {

// Eq. (6): 2 |y - m| / r - 1, with m the midpoint and r the range. Infinite ranges never bind.
inline double bound_row(double y, double lower, double upper) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return -1.0;
  return 2.0 * std::abs(y - 0.5 * (lower + upper)) / (upper - lower) - 1.0;
}

inline double sign(double x) {
  return (x > 0.0) - (x < 0.0);
}

}  // namespace

double bound_row_derivative(double y, double lower, double upper) {
  if (!std::isfinite(lower) || !std::isfinite(upper)) return 0.0;
  return 2.0 * sign(y - 0.5 * (lower + upper)) / (upper - lower);
}

void evaluate_values(const SampleContext& ctx, const SampleState& s, SampleValues& v,
                     CoherentBroadPhase* broad) {
  const RobotModel& robot = *ctx.robot;
  forward_kinematics(robot, s.q.data(), v.fs);
  rnea(robot, v.fs, s.qd.data(), s.qdd.data(), v.tau.data());
  v.tcp_speed = tcp_velocity(robot, v.fs, s.qd.data()).norm();
  world_shapes(robot, v.fs, v.shapes);
  v.self = self_distance(robot, v.shapes);
  for (int e = 0; e < ctx.layout.n_external; ++e) {
    const Capsule& c = v.shapes[robot.external_shapes[e]];
    v.external[e] =
        broad ? broad->nearest(e, c, *ctx.scene, ctx.backend) : nearest_obstacle(c, *ctx.scene, ctx.backend);
  }
}

void evaluate_values_near(const SampleContext& ctx, const SampleState& s, const SampleValues& ref,
                          const Families& which, SampleValues& v) {
  const RobotModel& robot = *ctx.robot;
  if (which.any()) forward_kinematics(robot, s.q.data(), v.fs);
  if (which.torque) rnea(robot, v.fs, s.qd.data(), s.qdd.data(), v.tau.data());
  if (which.tcp) v.tcp_speed = tcp_velocity(robot, v.fs, s.qd.data()).norm();
  if (which.self || which.external) world_shapes(robot, v.fs, v.shapes);
  if (which.self && ref.self.pair >= 0) {
    const auto& [i, j] = robot.self_pairs[ref.self.pair];
    v.self = {distance_value(v.shapes[i], v.shapes[j]), ref.self.pair};
  }
  if (which.external) {
    for (int e = 0; e < ctx.layout.n_external; ++e) {
      const int k = ref.external[e].obstacle;
      if (k < 0) continue;
      v.external[e] = {
          obstacle_distance(v.shapes[robot.external_shapes[e]], ctx.scene->obstacles[k], ctx.backend), k};
    }
  }
}

void constraint_rows(const SampleContext& ctx, const LimitSet& lim, const SampleState& s,
                     const SampleValues& v, double* g) {
  const RowLayout& L = ctx.layout;
  for (int j = 0; j < L.dof; ++j) {
    g[L.q(j)] = bound_row(s.q[j], lim.q_lower[j], lim.q_upper[j]);
    g[L.qd(j)] = std::abs(s.qd[j]) / lim.qd_max[j] - 1.0;
    g[L.qdd(j)] = std::abs(s.qdd[j]) / lim.qdd_max[j] - 1.0;
    g[L.tau(j)] = std::abs(v.tau[j]) / lim.tau_max[j] - 1.0;
  }
  // Eq. (6) over [-v_max, v_max] rather than the paper's [0, v_max]: identical at the upper bound, but a
  // standstill (the ends of every trajectory) is not reported as an active row with a meaningless gradient.
  g[L.tcp()] = v.tcp_speed / lim.tcp_max - 1.0;
  g[L.self()] = ctx.robot->self_pairs.empty() ? -1.0 : lim.self_min_m - v.self.distance;
  for (int e = 0; e < L.n_external; ++e)
    g[L.external(e)] = v.external[e].obstacle < 0 ? -1.0 : lim.external_min_m[e] - v.external[e].distance;
}

}  // namespace knotspan
