// The strategies over the constraint families' one home: the closed-form kinematic rows are the families'
// derivatives, every strategy's row count is known without building it, and the shared opening of evaluate()
// counts and times every call the same way.
#include <gtest/gtest.h>

#include "gradients/gradient_points.hpp"
#include "planner/gradients/constraint_function.hpp"
#include "planner/gradients/hybrid_sensitivity.hpp"
#include "planner/problem/constraint_families.hpp"
#include "planner/robot/dynamics.hpp"

namespace knotspan {
namespace {

TEST(FamilyDerivatives, KinematicSensitivityIsTheFamilyDerivatives) {
  TrajectoryProblem p = test::gradient_problem(9, true);
  const std::vector<double> z = test::GradientPoint{9, true, test::PointKind::kNearLineFast, 11}.z(p);
  const LimitSet& l = p.solver_limits();
  const RowLayout& L = p.layout();
  Evaluation e;
  evaluate(p, l, z.data(), e);
  RowSensitivity sens;
  int nonzero = 0;
  for (int i = 0; i < p.num_samples(); ++i) {
    const SampleState& s = e.states[i];
    kinematic_sensitivity(p, l, s, sens);
    for (int j = 0; j < L.dof; ++j) {
      EXPECT_EQ(sens.dq(L.q(j), j), family::position_derivative(l, j, s.q[j]));
      EXPECT_EQ(sens.dqd(L.qd(j), j), family::velocity_derivative(l, j, s.qd[j]));
      EXPECT_EQ(sens.dqdd(L.qdd(j), j), family::acceleration_derivative(l, j, s.qdd[j]));
      nonzero += sens.dqd(L.qd(j), j) != 0.0;
    }
  }
  EXPECT_GT(nonzero, p.num_samples());
}

TEST(FamilyDerivatives, JerkSensitivityIsTheFamilyDerivative) {
  TrajectoryProblem p = test::gradient_problem(9, true, false, false, true);
  ASSERT_TRUE(p.layout().has_jerk());
  const std::vector<double> z = test::GradientPoint{9, true, test::PointKind::kNearLineFast, 11}.z(p);
  const LimitSet& l = p.solver_limits();
  Evaluation e;
  evaluate(p, l, z.data(), e);
  RowSensitivity sens;
  int nonzero = 0;
  for (int i = 0; i < p.num_samples(); ++i) {
    kinematic_sensitivity(p, l, e.states[i], sens);
    for (int j = 0; j < p.dof(); ++j) {
      EXPECT_EQ(sens.djerk[j], family::jerk_derivative(l, j, e.states[i].qddd[j]));
      EXPECT_EQ(e.g(p.layout().jerk(j), i), family::jerk_row(l, j, e.states[i].qddd[j]));
      nonzero += sens.djerk[j] != 0.0;
    }
  }
  EXPECT_GT(nonzero, p.num_samples());
}

// The torque rate (RNEA's derivatives along the motion) is the time derivative of the spline's torque.
TEST(FamilyDerivatives, TorqueRateIsTheTimeDerivativeOfTheTorque) {
  TrajectoryProblem p = test::gradient_problem(9, true, false, false, true);
  ASSERT_TRUE(p.layout().has_torque_rate());
  const std::vector<double> z = test::GradientPoint{9, true, test::PointKind::kNearLine, 12}.z(p);
  Evaluation e;
  evaluate(p, p.solver_limits(), z.data(), e);
  const SplineTrajectory traj = p.trajectory(z.data());
  const double h = 1e-5 * traj.duration;
  double worst = 0.0, scale = 0.0;
  for (int i = 1; i + 1 < p.num_samples(); i += 7) {
    const double t = p.samples()[i].u * traj.duration;
    std::array<double, kMaxJoints> q, qd, qdd, tau_plus, tau_minus;
    traj.evaluate(t + h, q.data(), qd.data(), qdd.data());
    rnea(p.robot(), q.data(), qd.data(), qdd.data(), tau_plus.data());
    traj.evaluate(t - h, q.data(), qd.data(), qdd.data());
    rnea(p.robot(), q.data(), qd.data(), qdd.data(), tau_minus.data());
    for (int j = 0; j < p.dof(); ++j) {
      worst = std::max(worst, std::abs(e.values[i].tau_rate[j] - (tau_plus[j] - tau_minus[j]) / (2.0 * h)));
      scale = std::max(scale, std::abs(e.values[i].tau_rate[j]));
    }
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-5 * scale);
}

TEST(FamilyDerivatives, RowCountIsKnownWithoutBuildingTheStrategy) {
  TrajectoryProblem p = test::kitchen_problem(0);
  for (Method m : all_methods())
    EXPECT_EQ(num_constraint_rows(m, p), make_constraint_function(m, p, p.solver_limits())->num_rows())
        << method_name(m);
  EXPECT_EQ(num_constraint_rows(Method::kSpdup2, p), 110 * 33);
  EXPECT_EQ(num_constraint_rows(Method::kAnalytic, p), 11 * 33);
}

TEST(FamilyDerivatives, EveryStrategyCountsAndTimesEvaluationsTheSameWay) {
  TrajectoryProblem p = test::kitchen_problem(0);
  const std::vector<double> z = test::GradientPoint{0, false, test::PointKind::kNearLine, 5}.z(p);
  for (Method m : {Method::kSpdup1, Method::kSpdup2, Method::kSpdup3, Method::kAnalytic}) {
    auto fn = make_constraint_function(m, p, p.solver_limits());
    std::vector<double> values(fn->num_rows()), again(fn->num_rows()),
        jac(static_cast<std::size_t>(fn->num_rows()) * p.num_z());
    fn->evaluate(z.data(), values.data(), nullptr);
    EXPECT_EQ(fn->timers.evaluations, 1);
    EXPECT_GT(fn->timers.constraint_s, 0.0);
    EXPECT_EQ(fn->timers.gradient_s, 0.0);  // values only: no Jacobian time
    fn->evaluate(z.data(), again.data(), jac.data());
    EXPECT_EQ(fn->timers.evaluations, 2);
    EXPECT_GT(fn->timers.gradient_s, 0.0);
    EXPECT_EQ(values, again) << method_name(m);
  }
}

}  // namespace
}  // namespace knotspan
