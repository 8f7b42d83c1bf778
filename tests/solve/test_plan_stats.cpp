// How the stats of several solves combine (plan_stats.hpp): which fields each combination adds, which it
// takes from the later solve and which it leaves to the caller.
#include <gtest/gtest.h>

#include "planner/solve/plan_stats.hpp"

namespace knotspan {
namespace {

PlanStats stats(long n_eval, double base, int rows, const std::string& status) {
  PlanStats s;
  s.n_eval = n_eval;
  s.compute_s = base;
  s.constraint_s = 0.25 * base;
  s.gradient_s = 0.5 * base;
  s.solver_s = 0.25 * base;
  s.qp_s = 0.125 * base;
  s.sqp_iterations = static_cast<int>(n_eval / 2);
  s.qp_iterations = static_cast<int>(n_eval / 4);
  s.attempts = 1;
  s.solver_rows = rows;
  s.solver_status = status;
  return s;
}

TEST(PlanStats, AddSolveSumsTheWorkTakesTheLaterStatusAndTheLargerRowCount) {
  PlanStats total = stats(40, 2.0, 300, "CONVERGED");
  add_solve(total, stats(20, 1.0, 100, "XTOL_REACHED"));
  EXPECT_EQ(total.n_eval, 60);
  EXPECT_DOUBLE_EQ(total.constraint_s, 0.75);
  EXPECT_DOUBLE_EQ(total.gradient_s, 1.5);
  EXPECT_DOUBLE_EQ(total.qp_s, 0.375);
  EXPECT_EQ(total.sqp_iterations, 30);
  EXPECT_EQ(total.qp_iterations, 15);
  EXPECT_EQ(total.attempts, 2);
  EXPECT_EQ(total.solver_status, "XTOL_REACHED");
  EXPECT_EQ(total.solver_rows, 300);
  // Wall time is the caller's: measured for the call, or added for solves run one after the other.
  EXPECT_DOUBLE_EQ(total.compute_s, 2.0);
  EXPECT_DOUBLE_EQ(total.solver_s, 0.5);
  add_wall_time(total, stats(20, 1.0, 100, "XTOL_REACHED"));
  EXPECT_DOUBLE_EQ(total.compute_s, 3.0);
  EXPECT_DOUBLE_EQ(total.solver_s, 0.75);
}

TEST(PlanStats, AReSolveTakesInTheEarlierWorkButStaysTheSameAttempt) {
  PlanStats later = stats(20, 1.0, 100, "CONVERGED");
  add_earlier_work(later, stats(40, 2.0, 300, "XTOL_REACHED"));
  EXPECT_EQ(later.n_eval, 60);
  EXPECT_DOUBLE_EQ(later.constraint_s, 0.75);
  EXPECT_DOUBLE_EQ(later.gradient_s, 1.5);
  EXPECT_DOUBLE_EQ(later.qp_s, 0.375);
  EXPECT_DOUBLE_EQ(later.compute_s, 3.0);
  EXPECT_DOUBLE_EQ(later.solver_s, 0.75);
  EXPECT_EQ(later.attempts, 1);
  EXPECT_EQ(later.sqp_iterations, 10);
  EXPECT_EQ(later.qp_iterations, 5);
  EXPECT_EQ(later.solver_status, "CONVERGED");
  EXPECT_EQ(later.solver_rows, 100);
}

TEST(PlanStats, AnEarlierLevelAddsItsWorkAndItsIterationsButStaysTheSameAttempt) {
  PlanStats later = stats(20, 1.0, 100, "CONVERGED");
  add_earlier_level(later, stats(40, 2.0, 300, "STALLED_FEASIBLE"));
  EXPECT_EQ(later.n_eval, 60);
  EXPECT_DOUBLE_EQ(later.qp_s, 0.375);
  EXPECT_DOUBLE_EQ(later.compute_s, 3.0);
  EXPECT_EQ(later.sqp_iterations, 30);  // unlike add_earlier_work
  EXPECT_EQ(later.qp_iterations, 15);
  EXPECT_EQ(later.attempts, 1);
  EXPECT_EQ(later.solver_status, "CONVERGED");
  EXPECT_EQ(later.solver_rows, 100);
}

TEST(PlanStats, AFailedWarmStartAddsItsEvaluationsAndOneAttemptToTheFallback) {
  PlanStats fallback = stats(200, 4.0, 300, "CONVERGED");
  fallback.attempts = 3;
  PlanStats warm = stats(50, 1.0, 300, "XTOL_REACHED");
  warm.attempts = 2;  // a warm start with a binding re-timing is still one attempt of replan()
  add_failed_warm_start(fallback, warm, 5.5);
  EXPECT_EQ(fallback.n_eval, 250);
  EXPECT_EQ(fallback.attempts, 4);
  EXPECT_DOUBLE_EQ(fallback.compute_s, 5.5);
  EXPECT_DOUBLE_EQ(fallback.constraint_s, 1.0);
  EXPECT_EQ(fallback.solver_status, "CONVERGED");
}

TEST(PlanStats, TheSolverShareIsWhatConstraintsAndJacobiansLeaveOfTheWallTime) {
  PlanStats s = stats(10, 1.0, 100, "CONVERGED");  // constraints 0.25 s, Jacobians 0.5 s
  set_wall_time(s, 2.0);
  EXPECT_DOUBLE_EQ(s.compute_s, 2.0);
  EXPECT_DOUBLE_EQ(s.solver_s, 1.25);
  // Timers of parallel attempts can sum to more than the call's wall time: never a negative share.
  set_wall_time(s, 0.5);
  EXPECT_DOUBLE_EQ(s.solver_s, 0.0);
}

}  // namespace
}  // namespace knotspan
