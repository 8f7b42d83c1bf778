#pragma once
// Time-optimal planning by SQP (NLopt's SLSQP): min T s.t. g(z) <= 0. The public entry of planner/solve; the
// pieces behind it: slsqp_rounds (one solve), refinement (re-solves after a miss, binding re-timing),
// multistart + attempt_choice (plan()), warm_start (replan()); their fixed choices are in driver_policy.hpp.
#include "planner/solve/plan.hpp"

namespace knotspan {

// One SLSQP run from z0.
Plan solve(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0);

// The user-facing entry: the initial guess of `options.guess`, and for the default mode restarts from
// perturbed guesses until one succeeds (the first success is returned; see README).
Plan plan(const TrajectoryProblem& problem, const PlanOptions& options);
// The same for a request: builds its problem (request.problem on request.world) and plans it with
// request.plan. The Plan holds no reference to the problem.
Plan plan(const PlanRequest& request);

// Warm start: re-plan from a previous solution (e.g. to a nearby goal); falls back to plan() if that fails.
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous);
// Same, from a previous plan: with the sqp solver its quasi-Newton model and active set are reused too.
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const Plan& previous);
// Same, with an explicit SQP warm start (null: from z only).
Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous,
            const sqp::SqpWarmStart* warm);

}  // namespace knotspan
