// knotspan's own convergence test: a converged solve ends at a point where every solver row (not only those
// SLSQP was given) is within the acceptance tolerances, and SLSQP never sees the position rows when the
// control points are bounded.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/gradients/constraint_function.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(Convergence, ConvergedPointsMeetTheAcceptanceTolerancesOnEveryRow) {
  int converged = 0, from_acceptable = 0;
  for (int task : {0, 5, 11, 19, 33, 40, 52, 61}) {
    TrajectoryProblem p = test::kitchen_problem(task);
    const std::vector<double> z0 = time_scaled_guess(p, straight_line_guess(p, 1.0), 0.97, 0.02, 120.0);
    SolverOptions slsqp;  // knotspan's test around SLSQP (the sqp's KKT test: test_sqp_plan.cpp)
    slsqp.solver = Solver::kSlsqp;
    const Plan plan = solve(p, slsqp, z0);
    if (plan.stats.solver_status != "CONVERGED") continue;
    ++converged;
    auto fn = make_constraint_function(Method::kSpdup3, p, p.solver_limits());
    auto acceptable = [&](const double* z, bool expect) {
      std::vector<double> g(fn->num_rows());
      fn->evaluate(z, g.data(), nullptr);
      bool ok = true;
      for (int i = 0; i < fn->num_rows(); ++i) {
        int sample = 0, row = 0;
        fn->locate(i, sample, row);
        const double tol = p.layout().is_collision(row) ? kAcceptClearance_m : kAcceptNormalised;
        ok = ok && g[i] <= tol;
        if (expect) {
          EXPECT_LE(g[i], tol) << "task " << task << " " << p.row_name(row) << " at sample " << sample;
        }
      }
      return ok;
    };
    acceptable(plan.z.data(), true);
    // From an acceptable guess a converged solve can only be faster (from a colliding one it may need to be
    // slower to go round).
    if (acceptable(z0.data(), false)) {
      ++from_acceptable;
      EXPECT_LT(plan.trajectory.duration, z0[p.t_index()]) << "task " << task;
    }
  }
  EXPECT_GE(converged, 3);
  EXPECT_GE(from_acceptable, 1);  // the duration check ran (task 52's straight line is clear)
}

TEST(Convergence, SolverIsNotGivenPositionRowsWhenControlPointsAreBounded) {
  TrajectoryProblem p = test::kitchen_problem(0);
  auto fn = make_constraint_function(Method::kSpdup3, p, p.solver_limits());
  SqpCallback bounded(*fn, p, true), all(*fn, p, false);
  EXPECT_EQ(all.num_solver_rows(), fn->num_rows());
  EXPECT_EQ(bounded.num_solver_rows(), fn->num_rows() - p.num_spans() * p.dof());
  for (int i : bounded.solver_rows()) {
    int sample = 0, row = 0;
    fn->locate(i, sample, row);
    EXPECT_NE(row_family(p.layout(), row), RowFamily::kPosition);
  }
}

}  // namespace
}  // namespace knotspan
