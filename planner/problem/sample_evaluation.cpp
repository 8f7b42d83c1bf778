#include "planner/problem/sample_evaluation.hpp"

#include <limits>

#include "planner/problem/constraint_families.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/robust_torque.hpp"

namespace knotspan {

void torque_rate(const RobotModel& robot, const SampleState& s, double* tau_rate, JointMatrix* mass) {
  const int n = robot.dof();
  JointMatrix dq, dqd, dqdd;
  std::array<double, kMaxJoints> tau;
  rnea_derivatives(robot, s.q.data(), s.qd.data(), s.qdd.data(), tau.data(), dq, dqd, dqdd);
  using Map = Eigen::Map<const JointVector>;
  Eigen::Map<JointVector>(tau_rate, n) =
      dq * Map(s.qd.data(), n) + dqd * Map(s.qdd.data(), n) + dqdd * Map(s.qddd.data(), n);
  if (mass) *mass = dqdd;
}

void sample_torques(const SampleContext& ctx, const FrameState& fs, const double* qd, const double* qdd,
                    double* tau) {
  if (ctx.robust)
    robust_torques(*ctx.robot, *ctx.robust, fs.R_parent.data(), qd, qdd, tau);
  else
    rnea(*ctx.robot, fs, qd, qdd, tau);
}

void sample_torque_rate(const SampleContext& ctx, const SampleState& s, double* tau_rate, JointMatrix* mass) {
  if (ctx.robust)
    robust_torque_rates(*ctx.robot, *ctx.robust, s.q.data(), s.qd.data(), s.qdd.data(), s.qddd.data(), tau_rate,
                        mass);
  else
    torque_rate(*ctx.robot, s, tau_rate, mass);
}

void evaluate_motion(const SampleContext& ctx, const SampleState& s, SampleValues& v) {
  const RobotModel& robot = *ctx.robot;
  forward_kinematics(robot, s.q.data(), v.fs);
  sample_torques(ctx, v.fs, s.qd.data(), s.qdd.data(), v.tau.data());
  v.tcp_speed = tcp_velocity(robot, v.fs, s.qd.data()).norm();
  if (ctx.layout.has_torque_rate()) sample_torque_rate(ctx, s, v.tau_rate.data());
}

void evaluate_values(const SampleContext& ctx, const SampleState& s, SampleValues& v,
                     CoherentBroadPhase* broad, const double* far) {
  const RobotModel& robot = *ctx.robot;
  evaluate_motion(ctx, s, v);
  world_shapes(robot, v.fs, v.shapes);
  v.self = self_distance(robot, v.shapes);
  for (int e = 0; e < ctx.layout.n_external; ++e) {
    const RobotShape& c = v.shapes[robot.external_shapes[e]];
    v.external[e] =
        broad ? broad->nearest(e, c, *ctx.scene, ctx.backend, far ? far[e] : std::numeric_limits<double>::infinity())
              : nearest_obstacle(c, *ctx.scene, ctx.backend);
  }
}

void evaluate_values_near_joint(const SampleContext& ctx, const SampleState& s, const SampleValues& ref,
                                const Families& which, int moved, SampleValues& v) {
  const RobotModel& robot = *ctx.robot;
  if (!which.any()) return;
  v.fs = ref.fs;
  forward_kinematics_joint_moved(robot, s.q.data(), moved, v.fs);
  if (which.torque) sample_torques(ctx, v.fs, s.qd.data(), s.qdd.data(), v.tau.data());
  if (which.torque_rate && ctx.layout.has_torque_rate()) sample_torque_rate(ctx, s, v.tau_rate.data());
  if (which.tcp) v.tcp_speed = tcp_velocity(robot, v.fs, s.qd.data()).norm();
  if (!(which.self || which.external)) return;
  // Shapes on the base link (body -1) and on the bodies before `moved` stay where they were.
  const auto moves = [&](int shape) { return robot.shapes[static_cast<std::size_t>(shape)].body >= moved; };
  for (std::size_t i = 0; i < robot.shapes.size(); ++i)
    v.shapes[i] = moves(static_cast<int>(i)) ? world_shape(robot, v.fs, static_cast<int>(i)) : ref.shapes[i];
  if (which.self && ref.self.pair >= 0) {
    const auto& [i, j] = robot.self_pairs[ref.self.pair];
    v.self = moves(i) || moves(j) ? SelfDistance{distance_value(v.shapes[i], v.shapes[j]), ref.self.pair} : ref.self;
  }
  if (which.external) {
    for (int e = 0; e < ctx.layout.n_external; ++e) {
      const int k = ref.external[e].obstacle;
      if (k < 0) continue;
      const int shape = robot.external_shapes[e];
      v.external[e] = moves(shape) ? NearestObstacle{obstacle_distance(v.shapes[shape], ctx.scene->obstacles[k],
                                                                       ctx.backend),
                                                     k}
                                   : ref.external[e];
    }
  }
}

void constraint_rows(const SampleContext& ctx, const LimitSet& lim, const SampleState& s,
                     const SampleValues& v, double* g) {
  const RowLayout& L = ctx.layout;
  for (int j = 0; j < L.dof; ++j) {
    g[L.q(j)] = family::position_row(lim, j, s.q[j]);
    g[L.qd(j)] = family::velocity_row(lim, j, s.qd[j]);
    g[L.qdd(j)] = family::acceleration_row(lim, j, s.qdd[j]);
    g[L.tau(j)] = family::torque_row(lim, j, v.tau[j]);
  }
  if (L.has_jerk())
    for (int j = 0; j < L.dof; ++j) g[L.jerk(j)] = family::jerk_row(lim, j, s.qddd[j]);
  if (L.has_torque_rate())
    for (int j = 0; j < L.dof; ++j) g[L.torque_rate(j)] = family::torque_rate_row(lim, j, v.tau_rate[j]);
  g[L.tcp()] = family::tcp_speed_row(lim, v.tcp_speed);
  g[L.self()] = family::clearance_row(lim.self_min_m, v.self.distance, !ctx.robot->self_pairs.empty());
  for (int e = 0; e < L.n_external; ++e)
    g[L.external(e)] =
        family::clearance_row(lim.external_min_m[e], v.external[e].distance, v.external[e].obstacle >= 0);
}

}  // namespace knotspan
