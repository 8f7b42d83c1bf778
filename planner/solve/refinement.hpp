#pragma once
// What follows a solve: a plan that is acceptable at its samples but tunnels through an obstacle between
// two of them is solved again from its guess at twice the samples per span; a plan that misses the true
// limits only between samples, and only slightly, is re-solved from where it ended against tightened limits
// (each judged against the original problem), and solved at twice the samples per span too when it still
// misses between samples after those rounds (from itself, then, if that finds no plan, from its guess); and a
// successful plan with no binding duration-dependent row is re-timed to its binding limit and solved on from
// there (time_optimality.hpp). Internal to planner/solve.
#include <optional>
#include <vector>

#include "planner/solve/driver_policy.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

// One solve from z0 (slsqp_rounds.hpp) with these repairs; the result is judged against `problem`.
Plan solve_refined(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0);

// The options of the re-solve after `worst` (judged against the true limits of a problem with options
// `base`) missed: limits tightened by twice the overshoot, or the clearance margin grown by twice the
// deficit, and by more than the acceptance slack. Empty when the miss is not a slight one (or no miss).
std::optional<ProblemOptions> tightened_options(const ProblemOptions& base, const WorstConstraint& worst,
                                                const DriverPolicy& policy);

}  // namespace knotspan
