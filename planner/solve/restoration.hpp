#pragma once
// The sqp's restoration when it has one guess to solve (the paper protocol's random guess): a plan that
// meets no row set at its samples, i.e. the sqp ended at a local minimum of the violation, is solved again
// from a point IPOPT reaches from the same guess that meets every row (ipopt_feasibility.hpp), if it reaches
// one. The default guess's multistart does not use it: there the next attempt, a new guess, costs a
// fraction of an IPOPT call. Internal to planner/solve.
#include <vector>

#include "planner/solve/plan.hpp"

namespace knotspan {

// IPOPT iterations a restoration may take. On the 20 runs of the paper protocol's seed 1 the sqp finds no
// plan for (2026-12-18): 300 -> 10 points that meet every row, 1000 -> 15, the slowest found after 7 s;
// a search that finds none costs ~10 s at 1000.
inline constexpr int kRestorationIterations = 1000;

// Whether `failed` (the sqp's plan from a single guess) is one restoration is for: its samples miss a row.
bool needs_restoration(const Plan& failed);

// `failed` solved again as above (solve_refined from IPOPT's point) within options.time_limit_s: the new
// plan if it succeeds, else `failed`; either way with the work of both and a note of what was done.
Plan restored_plan(const TrajectoryProblem& problem, const SolverOptions& options, const std::vector<double>& guess,
                   Plan failed);

}  // namespace knotspan
