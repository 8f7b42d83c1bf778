#include "planner/gradients/hybrid_sensitivity.hpp"

#include <algorithm>
#include <cmath>

#include "planner/gradients/constraint_function.hpp"
#include "planner/problem/constraint_families.hpp"
#include "planner/robot/dynamics.hpp"

namespace knotspan {

void kinematic_sensitivity(const TrajectoryProblem& problem, const LimitSet& lim, const SampleState& s,
                           RowSensitivity& out) {
  const RowLayout& L = problem.layout();
  const int n = L.dof, R = L.rows();
  out.dq.setZero(R, n);
  out.dqd.setZero(R, n);
  out.dqdd.setZero(R, n);
  // Closed form for the decoupled rows (eqs. 14-16).
  for (int j = 0; j < n; ++j) {
    out.dq(L.q(j), j) = family::position_derivative(lim, j, s.q[j]);
    out.dqd(L.qd(j), j) = family::velocity_derivative(lim, j, s.qd[j]);
    out.dqdd(L.qdd(j), j) = family::acceleration_derivative(lim, j, s.qdd[j]);
  }
  if (L.has_jerk())
    for (int j = 0; j < n; ++j) out.djerk[j] = family::jerk_derivative(lim, j, s.qddd[j]);
  if (L.has_torque_rate()) out.dqddd.setZero(R, n);
}

void torque_rate_sensitivity(const TrajectoryProblem& problem, const LimitSet& lim, const SampleState& s,
                             const SampleValues& v, bool central, RowSensitivity& out) {
  const RowLayout& L = problem.layout();
  const int n = L.dof;
  const SampleContext& ctx = problem.context();
  std::array<double, kMaxJoints> dg, plus, minus;
  for (int i = 0; i < n; ++i) dg[i] = family::torque_rate_derivative(lim, i, v.tau_rate[i]);
  JointMatrix mass;
  sample_torque_rate(ctx, s, plus.data(), &mass);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out.dqddd(L.torque_rate(i), j) = dg[i] * mass(i, j);
  const double base_step = central ? kCentralDifferenceStep : kFiniteDifferenceStep;
  SampleState p = s;
  // d/dx of every torque-rate row for one state variable x (q_j, qd_j or qdd_j), into column j of `into`.
  const auto differentiate = [&](double& x, RowSensitivity::Mat& into, int j) {
    const double x0 = x, h = base_step * std::max(1.0, std::abs(x0));
    x = x0 + h;
    sample_torque_rate(ctx, p, plus.data());
    if (central) {
      x = x0 - h;
      sample_torque_rate(ctx, p, minus.data());
    }
    x = x0;
    for (int i = 0; i < n; ++i)
      into(L.torque_rate(i), j) =
          dg[i] * (central ? (plus[i] - minus[i]) / (2.0 * h) : (plus[i] - v.tau_rate[i]) / h);
  };
  for (int j = 0; j < n; ++j) {
    differentiate(p.q[j], out.dq, j);
    differentiate(p.qd[j], out.dqd, j);
    differentiate(p.qdd[j], out.dqdd, j);
  }
}

void hybrid_sensitivity(const TrajectoryProblem& problem, const LimitSet& lim, const SampleState& s,
                        const SampleValues& v, const Families& need, RowSensitivity& out) {
  const RowLayout& L = problem.layout();
  const int n = L.dof;
  const SampleContext& ctx = problem.context();
  const RobotModel& robot = problem.robot();
  kinematic_sensitivity(problem, lim, s, out);
  if (!need.any()) return;
  if (need.torque_rate && L.has_torque_rate()) torque_rate_sensitivity(problem, lim, s, v, false, out);

  // dg/dy of the coupled rows: the differences are taken on the physical values y, which are smooth.
  std::array<double, kMaxJoints> dg_dtau;
  for (int i = 0; i < n; ++i) dg_dtau[i] = family::torque_derivative(lim, i, v.tau[i]);
  const double dg_dtcp = family::tcp_speed_derivative(lim), dg_dd = family::kClearanceDerivative;
  const double h = kFiniteDifferenceStep, inv_h = 1.0 / h;

  SampleState p = s;
  SampleValues w;
  std::array<double, kMaxJoints> tau;
  Families q_fam = need;
  q_fam.torque_rate = false;  // differentiated above
  for (int j = 0; j < n; ++j) {
    // q_j: every coupled family.
    p.q[j] = s.q[j] + h;
    evaluate_values_near_joint(ctx, p, v, q_fam, j, w);
    p.q[j] = s.q[j];
    if (need.torque)
      for (int i = 0; i < n; ++i) out.dq(L.tau(i), j) = dg_dtau[i] * (w.tau[i] - v.tau[i]) * inv_h;
    if (need.tcp) out.dq(L.tcp(), j) = dg_dtcp * (w.tcp_speed - v.tcp_speed) * inv_h;
    if (need.self && v.self.pair >= 0)
      out.dq(L.self(), j) = dg_dd * (w.self.distance - v.self.distance) * inv_h;
    if (need.external)
      for (int e = 0; e < L.n_external; ++e)
        if (v.external[e].obstacle >= 0)
          out.dq(L.external(e), j) = dg_dd * (w.external[e].distance - v.external[e].distance) * inv_h;
    // qd_j: torque (Coriolis) and TCP speed; FK is unchanged so it is reused. The steps on qd and qdd scale
    // with their size: at short T they reach 1e2..1e4 (rad/s, rad/s^2), where an absolute 1e-7 is ~1e-10
    // relative and the difference is rounding (eps |tau| / h, up to ~2e-4 of a torque row's scale).
    if (need.torque || need.tcp) {
      const double hd = h * std::max(1.0, std::abs(s.qd[j])), inv_hd = 1.0 / hd;
      p.qd[j] = s.qd[j] + hd;
      if (need.torque) {
        sample_torques(ctx, v.fs, p.qd.data(), p.qdd.data(), tau.data());
        for (int i = 0; i < n; ++i) out.dqd(L.tau(i), j) = dg_dtau[i] * (tau[i] - v.tau[i]) * inv_hd;
      }
      if (need.tcp) {
        const double speed = tcp_velocity(robot, v.fs, p.qd.data()).norm();
        out.dqd(L.tcp(), j) = dg_dtcp * (speed - v.tcp_speed) * inv_hd;
      }
      p.qd[j] = s.qd[j];
    }
    // qdd_j: torque only.
    if (need.torque) {
      const double hdd = h * std::max(1.0, std::abs(s.qdd[j]));
      p.qdd[j] = s.qdd[j] + hdd;
      sample_torques(ctx, v.fs, p.qd.data(), p.qdd.data(), tau.data());
      for (int i = 0; i < n; ++i) out.dqdd(L.tau(i), j) = dg_dtau[i] * (tau[i] - v.tau[i]) / hdd;
      p.qdd[j] = s.qdd[j];
    }
  }
}

void state_time_derivative(const TrajectoryProblem& problem, const SampleBasis& b, const SampleState& s,
                           const Eigen::MatrixXd& dC_dT, double T, RowSensitivity& out) {
  const int n = problem.dof(), p = problem.basis().degree();
  for (int j = 0; j < n; ++j) {
    double d0, d1, d2;
    b.combine(dC_dT, j, p, d0, d1, d2);
    out.dq_dT[j] = d0;
    out.dqd_dT[j] = -s.qd[j] / T + d1 / T;
    out.dqdd_dT[j] = -2.0 * s.qdd[j] / T + d2 / (T * T);
  }
  if (!problem.layout().needs_jerk()) return;
  for (int j = 0; j < n; ++j)
    out.djerk_dT[j] = -3.0 * s.qddd[j] / T + b.combine_third(dC_dT, j, p) / (T * T * T);
}

namespace {

// put(column, value) for the row's support in ascending columns (joint-major control points, then T).
template <class Put>
void chain_row(const TrajectoryProblem& problem, const SampleBasis& b, double T, const RowSensitivity& sens,
               int r, Put put) {
  const RowLayout& L = problem.layout();
  const int n = L.dof, p = problem.basis().degree();
  const double inv_t = 1.0 / T, inv_t2 = inv_t * inv_t;
  // Decoupled rows depend on one joint only.
  const int j_begin = L.is_joint_local(r) ? r % n : 0;
  const int j_end = L.is_joint_local(r) ? j_begin + 1 : n;
  if (row_family(L, r) == RowFamily::kJerk) {  // jerk = sum_k c_k B'''_k / T^3: one joint, one term
    const int j = j_begin;
    const double d = sens.djerk[j] * inv_t2 * inv_t;
    for (int k = 0; k <= p; ++k) {
      const int cp = b.first + k;
      if (problem.is_mutable(cp)) put(problem.z_index(j, cp), d * b.b3[k]);
    }
    put(problem.t_index(), sens.djerk[j] * sens.djerk_dT[j]);
    return;
  }
  if (row_family(L, r) == RowFamily::kTorqueRate) {  // also through every joint's jerk
    const double inv_t3 = inv_t2 * inv_t;
    double dT = 0.0;
    for (int j = 0; j < n; ++j) {
      const double a = sens.dq(r, j), bd = sens.dqd(r, j) * inv_t, c = sens.dqdd(r, j) * inv_t2,
                   d = sens.dqddd(r, j) * inv_t3;
      for (int k = 0; k <= p; ++k) {
        const int cp = b.first + k;
        if (problem.is_mutable(cp))
          put(problem.z_index(j, cp), a * b.b0[k] + bd * b.b1[k] + c * b.b2[k] + d * b.b3[k]);
      }
      dT += sens.dq(r, j) * sens.dq_dT[j] + sens.dqd(r, j) * sens.dqd_dT[j] + sens.dqdd(r, j) * sens.dqdd_dT[j] +
            sens.dqddd(r, j) * sens.djerk_dT[j];
    }
    put(problem.t_index(), dT);
    return;
  }
  double dT = 0.0;
  for (int j = j_begin; j < j_end; ++j) {
    const double a = sens.dq(r, j), bd = sens.dqd(r, j) * inv_t, c = sens.dqdd(r, j) * inv_t2;
    for (int k = 0; k <= p; ++k) {
      const int cp = b.first + k;
      if (!problem.is_mutable(cp)) continue;
      put(problem.z_index(j, cp), a * b.b0[k] + bd * b.b1[k] + c * b.b2[k]);
    }
    dT += sens.dq(r, j) * sens.dq_dT[j] + sens.dqd(r, j) * sens.dqd_dT[j] + sens.dqdd(r, j) * sens.dqdd_dT[j];
  }
  put(problem.t_index(), dT);
}

}  // namespace

void chain_row_to_z(const TrajectoryProblem& problem, const SampleBasis& b, double T,
                    const RowSensitivity& sens, int r, double* jac) {
  chain_row(problem, b, T, sens, r, [jac](int col, double v) { jac[col] = v; });
}

void chain_row_to_z(const TrajectoryProblem& problem, const SampleBasis& b, double T,
                    const RowSensitivity& sens, int r, sqp::SparseRows& J) {
  chain_row(problem, b, T, sens, r, [&J](int col, double v) { J.push(col, v); });
  J.end_row();
}

}  // namespace knotspan
