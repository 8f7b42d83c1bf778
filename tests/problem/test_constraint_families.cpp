// The constraint families' one home (constraint_families.hpp): every family's row is eq. (6) of its physical
// quantity, its derivative dg/dy matches a central difference of the row away from the kink of |.| (and is 0
// at the kink, the paper's sign(0) = 0), constraint_rows() builds a sample's rows from exactly these rules,
// and a kitchen sample's rows match references computed by other routes (finite differences in time, RNEA,
// FCL distances).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "planner/problem/constraint_families.hpp"
#include "planner/problem/evaluation.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

using RowFn = std::function<double(double)>;

// About half of task 0's duration_estimate() (planner/solve/initial_guess, 0.732 s): a point, not an expected
// value, fast enough that torque and TCP-speed rows matter.
constexpr double kDuration = 0.366;

// Central difference of a row in its quantity, with a step far from the kink and from rounding.
double central_difference(const RowFn& row, double y) {
  const double h = 1e-6 * std::max(1.0, std::abs(y));
  return (row(y + h) - row(y - h)) / (2.0 * h);
}

// The derivative matches the difference on both sides of the kink at `kink` and is exactly 0 at it.
void expect_derivative_matches(const RowFn& row, const RowFn& derivative, double kink, double scale) {
  for (const double offset : {-0.7, -0.2, 0.3, 0.9}) {
    const double y = kink + offset * scale;
    EXPECT_NEAR(derivative(y), central_difference(row, y), 1e-7 * std::abs(derivative(y))) << "y = " << y;
    EXPECT_NE(derivative(y), 0.0);
  }
  EXPECT_EQ(derivative(kink), 0.0);
}

struct KitchenLimits {
  TrajectoryProblem problem = test::kitchen_problem(0);
  const LimitSet& lim = problem.solver_limits();
};

TEST(ConstraintFamilies, JointRowsAreEquationSixAndTheirDerivativesMatchDifferences) {
  KitchenLimits k;
  const LimitSet& l = k.lim;
  for (int j = 0; j < k.problem.dof(); ++j) {
    const double mid = 0.5 * (l.q_lower[j] + l.q_upper[j]), range = l.q_upper[j] - l.q_lower[j];
    EXPECT_NEAR(family::position_row(l, j, l.q_upper[j]), 0.0, 1e-12);
    EXPECT_NEAR(family::position_row(l, j, l.q_lower[j]), 0.0, 1e-12);
    EXPECT_NEAR(family::position_row(l, j, mid), -1.0, 1e-12);
    expect_derivative_matches([&](double q) { return family::position_row(l, j, q); },
                              [&](double q) { return family::position_derivative(l, j, q); }, mid,
                              0.5 * range);
    EXPECT_NEAR(family::velocity_row(l, j, -l.qd_max[j]), 0.0, 1e-12);
    EXPECT_NEAR(family::acceleration_row(l, j, 0.5 * l.qdd_max[j]), -0.5, 1e-12);
    EXPECT_NEAR(family::torque_row(l, j, 2.0 * l.tau_max[j]), 1.0, 1e-12);
    expect_derivative_matches([&](double v) { return family::velocity_row(l, j, v); },
                              [&](double v) { return family::velocity_derivative(l, j, v); }, 0.0,
                              l.qd_max[j]);
    expect_derivative_matches([&](double a) { return family::acceleration_row(l, j, a); },
                              [&](double a) { return family::acceleration_derivative(l, j, a); }, 0.0,
                              l.qdd_max[j]);
    expect_derivative_matches([&](double t) { return family::torque_row(l, j, t); },
                              [&](double t) { return family::torque_derivative(l, j, t); }, 0.0,
                              l.tau_max[j]);
  }
}

TEST(ConstraintFamilies, UnboundedJointNeverBinds) {
  KitchenLimits k;
  LimitSet l = k.lim;
  l.q_lower[1] = -std::numeric_limits<double>::infinity();
  l.q_upper[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(family::position_row(l, 1, 123.0), -1.0);
  EXPECT_EQ(family::position_derivative(l, 1, 123.0), 0.0);
}

TEST(ConstraintFamilies, TcpSpeedAndClearanceRowsAndDerivatives) {
  KitchenLimits k;
  const LimitSet& l = k.lim;
  EXPECT_EQ(family::tcp_speed_row(l, 0.0), -1.0);  // a standing arm is not an active row
  EXPECT_NEAR(family::tcp_speed_row(l, l.tcp_max), 0.0, 1e-12);
  for (const double v : {0.1, 0.5, 1.5})
    EXPECT_NEAR(family::tcp_speed_derivative(l),
                central_difference([&](double s) { return family::tcp_speed_row(l, s); }, v * l.tcp_max),
                1e-7 * family::tcp_speed_derivative(l));
  EXPECT_NEAR(family::clearance_row(0.01, 0.01, true), 0.0, 1e-15);
  EXPECT_NEAR(family::clearance_row(0.01, 0.25, true), -0.24, 1e-15);  // metres, not normalised
  EXPECT_EQ(family::clearance_row(0.01, -5.0, false), -1.0);           // nothing measured: never binds
  for (const double d : {-0.02, 0.003, 0.4})
    EXPECT_NEAR(family::kClearanceDerivative,
                central_difference([](double x) { return family::clearance_row(0.01, x, true); }, d), 1e-9);
}

// One evaluation of kitchen task 0 along the straight line at kDuration (the line passes through obstacles).
struct KitchenEvaluation {
  TrajectoryProblem problem = test::kitchen_problem(0);
  Evaluation e;
  KitchenEvaluation() {
    // straight_line_guess() (planner/solve) written out: control point k at its Greville abscissa on the
    // line.
    const BoundaryState &a = problem.start(), &b = problem.goal();
    std::vector<double> z(problem.num_z());
    for (int k : problem.mutable_controls())
      for (int j = 0; j < problem.dof(); ++j)
        z[problem.z_index(j, k)] = a.q[j] + problem.basis().greville(k) * (b.q[j] - a.q[j]);
    z[problem.t_index()] = kDuration;
    evaluate(problem, problem.solver_limits(), z.data(), e);
  }
};

TEST(ConstraintFamilies, ConstraintRowsAreTheFamilyRules) {
  KitchenEvaluation k;
  const TrajectoryProblem& p = k.problem;
  const LimitSet& l = p.solver_limits();
  const RowLayout& L = p.layout();
  for (int i = 0; i < p.num_samples(); ++i) {
    const SampleState& s = k.e.states[i];
    const SampleValues& v = k.e.values[i];
    for (int j = 0; j < L.dof; ++j) {
      EXPECT_EQ(k.e.g(L.q(j), i), family::position_row(l, j, s.q[j]));
      EXPECT_EQ(k.e.g(L.qd(j), i), family::velocity_row(l, j, s.qd[j]));
      EXPECT_EQ(k.e.g(L.qdd(j), i), family::acceleration_row(l, j, s.qdd[j]));
      EXPECT_EQ(k.e.g(L.tau(j), i), family::torque_row(l, j, v.tau[j]));
    }
    EXPECT_EQ(k.e.g(L.tcp(), i), family::tcp_speed_row(l, v.tcp_speed));
    EXPECT_EQ(k.e.g(L.self(), i),
              family::clearance_row(l.self_min_m, v.self.distance, !p.robot().self_pairs.empty()));
    for (int e = 0; e < L.n_external; ++e)
      EXPECT_EQ(k.e.g(L.external(e), i), family::clearance_row(l.external_min_m[e], v.external[e].distance,
                                                               v.external[e].obstacle >= 0));
  }
}

// Sample 37's rows against references computed here by other routes than the evaluation's: the joint states
// as central differences in time of the spline's positions (not its derivative tables), the torques by RNEA
// at those states (RNEA itself is held to MuJoCo's inverse dynamics in tests/robot), the TCP speed as the
// central difference of the TCP's position, and the clearances by FCL (the reference distance backend) where
// no shape penetrates; a penetrating row must penetrate by FCL too. The families' rules turn each quantity
// into its row (eq. (6), tested above).
TEST(ConstraintFamilies, KitchenSampleRowsMatchIndependentReferences) {
  KitchenEvaluation k;
  const TrajectoryProblem& p = k.problem;
  const LimitSet& l = p.solver_limits();
  const RowLayout& L = p.layout();
  const RobotModel& robot = p.robot();
  const int i = 37, n = p.dof();
  std::vector<double> z(p.num_z());
  // The same point KitchenEvaluation evaluated (straight line at kDuration).
  for (int kk : p.mutable_controls())
    for (int j = 0; j < n; ++j)
      z[p.z_index(j, kk)] = p.start().q[j] + p.basis().greville(kk) * (p.goal().q[j] - p.start().q[j]);
  z[p.t_index()] = kDuration;
  const SplineTrajectory traj = p.trajectory(z.data());
  const double t = p.samples()[i].u * kDuration, h = 1e-4;
  auto q_at = [&](double at) {
    std::vector<double> q(n);
    traj.evaluate(at, q.data(), nullptr, nullptr);
    return q;
  };
  const std::vector<double> q = q_at(t), qp = q_at(t + h), qm = q_at(t - h), qpp = q_at(t + 2 * h),
                            qmm = q_at(t - 2 * h);
  std::vector<double> qd(n), qdd(n);
  for (int j = 0; j < n; ++j) {
    // Fourth-order central differences: truncation ~h^4, rounding ~1e-16 / h^2 of the positions.
    qd[j] = (8.0 * (qp[j] - qm[j]) - (qpp[j] - qmm[j])) / (12.0 * h);
    qdd[j] = (16.0 * (qp[j] + qm[j]) - (qpp[j] + qmm[j]) - 30.0 * q[j]) / (12.0 * h * h);
  }
  std::vector<double> tau(n);
  rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
  auto tcp_at = [&](const std::vector<double>& at) {
    FrameState fs;
    forward_kinematics(robot, at.data(), fs);
    return tcp_position(robot, fs);
  };
  const double tcp_speed = ((8.0 * (tcp_at(qp) - tcp_at(qm)) - (tcp_at(qpp) - tcp_at(qmm))) / (12.0 * h)).norm();
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(k.e.g(L.q(j), i), family::position_row(l, j, q[j]), 1e-12) << j;
    EXPECT_NEAR(k.e.g(L.qd(j), i), family::velocity_row(l, j, qd[j]), 1e-7) << j;
    EXPECT_NEAR(k.e.g(L.qdd(j), i), family::acceleration_row(l, j, qdd[j]), 1e-5) << j;
    EXPECT_NEAR(k.e.g(L.tau(j), i), family::torque_row(l, j, tau[j]), 1e-5) << j;
  }
  EXPECT_NEAR(k.e.g(L.tcp(), i), family::tcp_speed_row(l, tcp_speed), 1e-7);
  // The kitchen point is fast and through obstacles: rows over their limits are part of what is compared.
  EXPECT_GT(k.e.g(L.tcp(), i), 0.0);

  ProblemOptions by_fcl;
  by_fcl.backend = DistanceBackend::kFcl;
  const TrajectoryProblem fcl_problem = test::kitchen_problem(0, by_fcl);
  Evaluation fcl;
  evaluate(fcl_problem, fcl_problem.solver_limits(), z.data(), fcl);
  int compared = 0, penetrating = 0;
  std::vector<int> clearance_rows{L.self()};
  for (int e = 0; e < L.n_external; ++e) clearance_rows.push_back(L.external(e));
  for (int r : clearance_rows) {
    const double required = r == L.self() ? l.self_min_m : l.external_min_m[r - L.external(0)];
    const double fast_row = k.e.g(r, i), fcl_row = fcl.g(r, i);
    if (fast_row > required || fcl_row > required) {  // a penetration (distance < 0): the same verdict by both
      ++penetrating;
      EXPECT_GT(fast_row, required) << p.row_name(r);
      EXPECT_GT(fcl_row, required) << p.row_name(r);
      continue;
    }
    ++compared;
    EXPECT_NEAR(fast_row, fcl_row, 1e-6) << p.row_name(r);
  }
  EXPECT_GE(compared, 4);
  EXPECT_GE(penetrating, 1);
}

TEST(ConstraintFamilies, RowNamesNameTheFamilyMember) {
  TrajectoryProblem p = test::kitchen_problem(0);
  const RowLayout& L = p.layout();
  const RobotModel& robot = p.robot();
  EXPECT_EQ(p.row_name(L.q(0)), "position[" + robot.bodies[0].joint_name + "]");
  EXPECT_EQ(p.row_name(L.qd(2)), "velocity[" + robot.bodies[2].joint_name + "]");
  EXPECT_EQ(p.row_name(L.qdd(5)), "acceleration[" + robot.bodies[5].joint_name + "]");
  EXPECT_EQ(p.row_name(L.tau(3)), "torque[" + robot.bodies[3].joint_name + "]");
  EXPECT_EQ(p.row_name(L.tcp()), "tcp_speed");
  EXPECT_EQ(p.row_name(L.self()), "self_collision");
  for (int e = 0; e < L.n_external; ++e) {
    EXPECT_EQ(family_member(L, L.external(e)), e);
    EXPECT_EQ(p.row_name(L.external(e)), "collision[" + robot.shapes[robot.external_shapes[e]].name + "]");
  }
  EXPECT_LE(L.rows(), kMaxRowsPerSample);
}

}  // namespace
}  // namespace knotspan
