#pragma once
// Time-optimal planning by SQP: min T s.t. g(z) <= 0, by knotspan's structured SQP (sqp_driver) or NLopt's
// SLSQP (slsqp_rounds), chosen by options.solver (kAuto: resolved_solver()). The public entry of
// planner/solve; the pieces behind it: slsqp_rounds / sqp_driver (one solve), clearance_guard (both solvers'
// re-solve of a plan that keeps too little clearance), refinement (re-solves after a
// miss, binding re-timing), multistart + attempt_choice (plan(), and auto's SLSQP after a failed sqp),
// warm_start (replan()); their fixed choices are in driver_policy.hpp.
#include "planner/solve/plan.hpp"

namespace knotspan {

/// One solve from z0 with knotspan's driver around it (restart rounds for SLSQP, the between-sample clearance
/// guard for both solvers); kAuto stands for the default mode's solver, the sqp.
Plan solve(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0);

/// The user-facing entry: the initial guess of `options.guess`, and for the default mode restarts from
/// perturbed guesses until one succeeds (the first success is returned; see README).
Plan plan(const TrajectoryProblem& problem, const PlanOptions& options);
/// The same for a request: builds its problem (request.problem on request.world) and plans it with
/// request.plan. The Plan holds no reference to the problem.
Plan plan(const PlanRequest& request);

/// Warm start: re-plan from a previous solution (e.g. to a nearby goal); falls back to plan() if that fails.
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous);
/// Same, from a previous plan: with the sqp solver its quasi-Newton model and active set are reused too.
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const Plan& previous);
/// Same, with an explicit SQP warm start (null: from z only).
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous,
            const sqp::SqpWarmStart* warm);

}  // namespace knotspan
