#include "planner/gradients/analytic_sensitivity.hpp"

#include "planner/problem/constraint_families.hpp"
#include "planner/robot/dynamics_derivatives.hpp"
#include "planner/robot/robust_torque.hpp"

namespace knotspan {

namespace {

// d(distance)/dq of a witness point p on a shape fixed to `body`, along the unit normal n (towards that
// shape).
void distance_gradient(const FrameState& fs, int body, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                       double scale, int n_joints, double* row_dq, int stride) {
  for (int k = 0; k <= body && k < n_joints; ++k)
    row_dq[k * stride] += scale * n.dot(fs.axis_world[k].cross(p - fs.p[k]));
}

}  // namespace

void analytic_sensitivity(const TrajectoryProblem& problem, const LimitSet& lim, const SampleState& s,
                          const SampleValues& v, const Families& need, RowSensitivity& out) {
  kinematic_sensitivity(problem, lim, s, out);
  const RowLayout& L = problem.layout();
  const int n = L.dof;
  const RobotModel& robot = problem.robot();
  const int stride = static_cast<int>(out.dq.rows());  // column-major: next joint is one column on
  const double dg_dd = family::kClearanceDerivative;   // clearance rows: g = required - distance

  if (need.torque) {
    JointMatrix dq, dqd, dqdd;
    std::array<double, kMaxJoints> tau;
    if (const RobustSet* set = problem.context().robust.get())
      robust_torque_derivatives(robot, *set, s.q.data(), s.qd.data(), s.qdd.data(), tau.data(), dq, dqd, dqdd);
    else
      rnea_derivatives(robot, s.q.data(), s.qd.data(), s.qdd.data(), tau.data(), dq, dqd, dqdd);
    for (int i = 0; i < n; ++i) {
      const double f = family::torque_derivative(lim, i, v.tau[i]);
      out.dq.row(L.tau(i)) = f * dq.row(i);
      out.dqd.row(L.tau(i)) = f * dqd.row(i);
      out.dqdd.row(L.tau(i)) = f * dqdd.row(i);
    }
  }
  if (need.torque_rate && L.has_torque_rate()) torque_rate_sensitivity(problem, lim, s, v, true, out);
  if (need.tcp && v.tcp_speed > 0.0) {
    const FrameState& fs = v.fs;
    const int body = robot.tcp_body;
    const Eigen::Vector3d x = tcp_position(robot, fs);
    PointJacobian J;
    point_jacobian(robot, fs, body, x, J);
    const Eigen::Vector3d vel = J * Eigen::Map<const JointVector>(s.qd.data(), n);
    const Eigen::Vector3d dir = vel / v.tcp_speed;
    const double f = family::tcp_speed_derivative(lim);
    Eigen::Vector3d inner = Eigen::Vector3d::Zero();  // sum_{i<k} qd_i z_i
    for (int k = 0; k < n; ++k) {
      out.dqd(L.tcp(), k) = f * dir.dot(J.col(k));
      if (k > body) continue;
      Eigen::Vector3d outer = Eigen::Vector3d::Zero();  // sum_{i>=k} qd_i J_i
      for (int i = k; i <= body; ++i) outer += s.qd[i] * J.col(i);
      out.dq(L.tcp(), k) = f * dir.dot(fs.axis_world[k].cross(outer) + inner.cross(J.col(k)));
      inner += s.qd[k] * fs.axis_world[k];
    }
  }
  if (need.self && v.self.pair >= 0) {
    const auto& [a, b] = robot.self_pairs[v.self.pair];
    const DistanceResult d = distance(v.shapes[a], v.shapes[b]);
    double* row = out.dq.data() + L.self();
    // dg/dq = dg/dd (n^T J_a(p_a) - n^T J_b(p_b)).
    distance_gradient(v.fs, robot.shapes[a].body, d.point_a, d.normal, dg_dd, n, row, stride);
    distance_gradient(v.fs, robot.shapes[b].body, d.point_b, d.normal, -dg_dd, n, row, stride);
  }
  if (need.external) {
    for (int e = 0; e < L.n_external; ++e) {
      const int k = v.external[e].obstacle;
      if (k < 0) continue;
      const int shape = robot.external_shapes[e];
      const DistanceResult d = obstacle_distance_result(v.shapes[shape], problem.scene().obstacles[k]);
      distance_gradient(v.fs, robot.shapes[shape].body, d.point_a, d.normal, dg_dd, n,
                        out.dq.data() + L.external(e), stride);
    }
  }
}

}  // namespace knotspan
