#pragma once
// The box bounds both solvers (SLSQP and planner/sqp) put on z. Internal to planner/solve.
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/request/plan_options.hpp"

namespace knotspan {

struct SolverBounds {
  std::vector<double> lower, upper;  // per z entry; +-HUGE_VAL where unbounded
};

// T within [options.min_duration_s, options.max_duration_s]; with `bound_controls`, every mutable control
// point within the solver's joint limits (by the convex-hull property the whole spline then is too), else
// unbounded.
SolverBounds solver_bounds(const TrajectoryProblem& problem, const SolverOptions& options,
                           bool bound_controls);

}  // namespace knotspan
