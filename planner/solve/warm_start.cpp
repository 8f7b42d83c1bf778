// replan(): a solve from a previous solution, carried over to the new boundary states; plan() when that
// fails.
#include <chrono>

#include "planner/solve/call_end.hpp"
#include "planner/solve/dense_work.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/refinement.hpp"
#include "planner/solve/sqp_driver.hpp"

namespace knotspan {

namespace {

// Carry the previous shape over to the new boundary states: blend the start and goal offsets along the
// spline (Greville abscissae), so the warm start meets the new ends without a kink.
void blend_to_new_ends(const TrajectoryProblem& problem, const SplineTrajectory& previous,
                       std::vector<double>& z) {
  const BSplineBasis& basis = problem.basis();
  const JointVector d_start = problem.start().q - previous.control.row(0).transpose();
  const JointVector d_goal = problem.goal().q - previous.control.row(basis.num_control() - 1).transpose();
  for (int k : problem.mutable_controls()) {
    const double g = basis.greville(k);
    for (int j = 0; j < problem.dof(); ++j)
      z[problem.z_index(j, k)] += (1.0 - g) * d_start[j] + g * d_goal[j];
  }
}

}  // namespace

Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous) {
  return replan(problem, options, previous, nullptr);
}

Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const Plan& previous) {
  return replan(problem, options, previous.trajectory, previous.sqp_warm.get());
}

Plan replan(const TrajectoryProblem& problem, const PlanOptions& given, const SplineTrajectory& previous,
            const sqp::SqpWarmStart* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  check_plan_options(given);
  // One deadline for the whole call: the warm start and the plan() it may fall back to share it.
  PlanOptions options = given;
  options.solver.deadline =
      given.solver.deadline.earlier(Deadline::after(given.time_limit_s)).cancelled_by(given.solver.cancel);
  const bool compatible =
      previous.control.rows() == problem.basis().num_control() && previous.dof() == problem.dof();
  std::vector<double> z =
      compatible ? problem.z_from(previous) : straight_line_guess(problem, duration_estimate(problem));
  if (compatible) blend_to_new_ends(problem, previous, z);
  // The SQP also carries over its quasi-Newton model and active set (same z layout: same K and dof).
  SolverOptions solver = stage_options(options.solver);
  solver.solver = resolved_solver(solver.solver, options.guess);
  check_dense_work(problem, solver);  // before any work
  Plan p = solver.solver == Solver::kSqp ? solve_with_sqp(problem, solver, z, compatible ? warm : nullptr)
                                         : solve_refined(problem, solver, z);
  if (p.success) {
    state_the_plan(p, problem, options);
    return p;
  }
  if (must_stop(options.solver)) {  // no time for the fallback: the warm start's plan, and why
    say_how_the_call_ended(p, options);
    state_the_plan(p, problem, options);
    return p;
  }
  Plan fallback = plan(problem, options);
  add_failed_warm_start(fallback.stats, p.stats, seconds_since(t0));
  return fallback;
}

}  // namespace knotspan
