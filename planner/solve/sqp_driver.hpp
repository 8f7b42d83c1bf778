#pragma once
// One solve of a knotspan problem by the structured SQP (planner/sqp): the same rows, bounds and verdict as
// the SLSQP path (slsqp_rounds.cpp), none of its restart rounds, re-timing or candidate choice; a plan that
// keeps under a third of the solver clearance margin anywhere is re-solved with the margin raised
// (driver_policy.hpp, sqp_min_clearance_share).
#include <vector>

#include "planner/solve/plan.hpp"

namespace knotspan {

// warm: the model and active set of an earlier solve (replan), or null.
Plan solve_with_sqp(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0,
                    const sqp::SqpWarmStart* warm = nullptr);

}  // namespace knotspan
