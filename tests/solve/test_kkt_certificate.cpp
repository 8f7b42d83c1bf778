// The KKT certificate (planner/solve/kkt_certificate.hpp) and the status it decides: on synthetic
// derivatives it accepts exactly the points with non-negative multipliers; on real plans, OPTIMAL needs a
// binding duration-dependent row, and a plan slowed down (every duration row slack) is never certified.
#include <gtest/gtest.h>

#include <random>

#include "planner/solve/call_end.hpp"
#include "planner/solve/kkt_certificate.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(KktResiduals, HoldWhereTheObjectiveGradientIsANonNegativeCombination) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> positive(0.0, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 4 + trial % 5, m = 1 + trial % 4;
    Eigen::MatrixXd G(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) G(i, j) = normal(rng);
    Eigen::VectorXd lambda(m);
    for (int j = 0; j < m; ++j) lambda[j] = 0.1 + positive(rng);
    const Eigen::VectorXd grad = -G * lambda;
    const KktCertificate ok = kkt_residuals(grad, G, Eigen::VectorXd::Zero(m), 1.0, 0.0);
    EXPECT_TRUE(ok.holds) << "trial " << trial << ": stationarity " << ok.stationarity;
    EXPECT_LT(ok.stationarity, 1e-9);
    // The opposite gradient would need negative multipliers: with m < n the residual stays large.
    const KktCertificate wrong = kkt_residuals(-grad, G, Eigen::VectorXd::Zero(m), 1.0, 0.0);
    EXPECT_FALSE(wrong.holds) << "trial " << trial;
    EXPECT_GT(wrong.stationarity, 0.1);
  }
}

TEST(KktResiduals, FailOnSlackThatCouldBuyTimeAndOnViolations) {
  const Eigen::VectorXd grad = Eigen::VectorXd::Unit(3, 2);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, 1);
  G(2, 0) = -1.0;  // multiplier 1 exactly
  EXPECT_TRUE(kkt_residuals(grad, G, Eigen::VectorXd::Zero(1), 2.0, 0.5).holds);
  const KktCertificate slack = kkt_residuals(grad, G, Eigen::VectorXd::Constant(1, 1e-3), 2.0, 0.5);
  EXPECT_FALSE(slack.holds);  // 1 x 1e-3 / 2 > 1e-4
  EXPECT_NEAR(slack.complementarity, 5e-4, 1e-8);  // the fit trades ~1e-7 of the multiplier for it
  EXPECT_FALSE(kkt_residuals(grad, G, Eigen::VectorXd::Zero(1), 2.0, 1.5).holds);  // a row 1.5 tol past
  const KktCertificate none = kkt_residuals(grad, Eigen::MatrixXd(3, 0), Eigen::VectorXd(0), 2.0, 0.0);
  EXPECT_FALSE(none.holds);
  EXPECT_NEAR(none.stationarity, 1.0, 1e-12);
}

TEST(PlanCertificate, OptimalPlansBindAndSlowedPlansAreNotCertified) {
  int optimal = 0;
  for (int task : {0, 27}) {
    const TrajectoryProblem p = test::kitchen_problem(task);
    const Plan plan = knotspan::plan(p, PlanOptions{});
    ASSERT_TRUE(plan.success) << plan.failure_reason;
    ASSERT_TRUE(plan.kkt.evaluated);
    EXPECT_EQ(plan.status, plan.kkt.holds ? PlanStatus::kOptimal : PlanStatus::kFeasible);
    EXPECT_LE(plan.kkt.primal, 1.0);
    if (plan.status == PlanStatus::kOptimal) {
      ++optimal;
      EXPECT_GE(plan.timing.value, -kAcceptNormalised) << "task " << task;
    }
    // The same path 20 % slower: every duration-dependent row slack, nothing stops T from shrinking.
    std::vector<double> slow = plan.z;
    slow[p.t_index()] *= 1.2;
    const KktCertificate c = kkt_certificate(p, slow, std::vector<double>(p.num_z(), -HUGE_VAL),
                                             std::vector<double>(p.num_z(), HUGE_VAL));
    EXPECT_FALSE(c.holds) << "task " << task;
    EXPECT_GT(c.stationarity, 0.5) << "task " << task;
    EXPECT_LE(c.primal, 1.0);
    EXPECT_GT(plan.duration_bound.lower_s, 0.0);
    EXPECT_GE(plan.trajectory.duration, plan.duration_bound.lower_s);
    EXPECT_NEAR(plan.duration_ratio, plan.trajectory.duration / plan.duration_bound.lower_s, 1e-12);
  }
  RecordProperty("optimal", optimal);
}

TEST(PlanStatus, EachFailureHasItsOwnCause) {
  PlanOptions o;
  Plan p;
  EXPECT_EQ(failure_status(p, o), PlanStatus::kLimitViolated);
  p.check.finite = false;
  EXPECT_EQ(failure_status(p, o), PlanStatus::kNonFinite);
  p.check.timed_out = true;
  EXPECT_EQ(failure_status(p, o), PlanStatus::kTimeLimit);
  p.check.timed_out = false;
  o.solver.deadline = Deadline::after(-1.0);
  EXPECT_EQ(failure_status(p, o), PlanStatus::kTimeLimit);
  const std::atomic<bool> cancel{true};
  o.solver.cancel = &cancel;
  EXPECT_EQ(failure_status(p, o), PlanStatus::kCancelled);
  for (PlanStatus s : {PlanStatus::kOptimal, PlanStatus::kFeasible, PlanStatus::kLimitViolated,
                       PlanStatus::kTimeLimit, PlanStatus::kCancelled, PlanStatus::kNonFinite})
    EXPECT_EQ(parse_plan_status(to_string(s)), s);
  EXPECT_FALSE(parse_plan_status("CONVERGED").has_value());
}

TEST(PlanStatus, ACancelledCallSaysSoOrPassedTheVerdict) {
  const TrajectoryProblem p = test::kitchen_problem(9);
  PlanOptions o;
  const std::atomic<bool> cancel{true};
  o.solver.cancel = &cancel;
  const Plan plan = knotspan::plan(p, o);
  EXPECT_EQ(is_success(plan.status), plan.success);
  if (!plan.success) {
    EXPECT_EQ(plan.status, PlanStatus::kCancelled) << to_string(plan.status);
  }
}

}  // namespace
}  // namespace knotspan
