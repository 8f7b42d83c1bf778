#pragma once
// One solve of a knotspan problem by the structured SQP (planner/sqp): the same rows, bounds and verdict as
// the SLSQP path (slsqp_rounds.cpp), none of its restart rounds, re-timing or candidate choice; the clearance
// guard of both solvers (clearance_guard.hpp) on its plan.
#include <vector>

#include "planner/solve/plan.hpp"

namespace knotspan {

// warm: the model and active set of an earlier solve (replan), or null.
Plan solve_with_sqp(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0,
                    const sqp::SqpWarmStart* warm = nullptr);

}  // namespace knotspan
