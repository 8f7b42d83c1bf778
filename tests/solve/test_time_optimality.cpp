// A time-optimal plan has a binding duration-dependent row (planner/solve/time_optimality.hpp): the margin is
// measured right, and the planner never returns a successful plan whose every such row is slack, even when
// SLSQP stops early (loose ftol/xtol made it return kitchen task 27 at T = 4.86 s with every row >= 3 %
// slack before plans were re-timed to their binding limit).
#include <gtest/gtest.h>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(TimingMargin, IsTheShareOfTheLimitTheTimedGuessUses) {
  const TrajectoryProblem p = test::kitchen_problem(0);
  const std::vector<double> line = straight_line_guess(p, duration_estimate(p));
  for (double fraction : {0.8, 0.95, 1.0}) {
    const std::vector<double> z = time_scaled_guess(p, line, fraction, 0.02, 120.0);
    const TimingMargin m = timing_margin(p, z.data());
    EXPECT_NEAR(m.value, fraction - 1.0, 2e-3) << "fraction " << fraction << ", row " << m.row;
    EXPECT_FALSE(m.row.empty());
    EXPECT_EQ(is_binding(m, kAcceptNormalised), fraction == 1.0);
  }
}

TEST(TimeOptimality, AnEarlyStoppingSolverStillReturnsABindingPlan) {
  const TrajectoryProblem p = test::kitchen_problem(27);
  PlanOptions o;
  o.solver.solver = Solver::kSlsqp;
  o.solver.ftol_rel = o.solver.xtol_rel = 0.3;  // SLSQP stops after a step or two
  const Plan plan = knotspan::plan(p, o);
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_GE(plan.timing.value, -kAcceptNormalised) << plan.timing.row << ", T = " << plan.trajectory.duration;
}

class DefaultPlans : public ::testing::TestWithParam<int> {};

TEST_P(DefaultPlans, HaveADurationDependentRowWithinOnePercentOfItsLimit) {
  const TrajectoryProblem p = test::kitchen_problem(GetParam());
  const Plan plan = knotspan::plan(p, PlanOptions{});
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_GE(plan.timing.value, -0.01) << plan.timing.row;
}

INSTANTIATE_TEST_SUITE_P(KitchenTasks, DefaultPlans, ::testing::Values(0, 9, 27, 45, 63));

}  // namespace
}  // namespace knotspan
