#pragma once
// Coarse to fine: a problem with many control points is first solved with fewer (same robot, scene, ends,
// limits, degree and samples per span), and that solution, refitted to the fine basis, is the fine solve's
// guess. Why: the sqp's cost grows much faster than K when it starts far from the solution (at K = 32 its QPs
// see ~100 active rows change per iteration for ~50 iterations), while from a refitted coarse solution the
// fine solve needs ~20 short iterations. Measured (kitchen, 8 tasks x 3 runs, sqp, pinned): K = 32 0.161 s
// directly, 0.074 s through K = 16 (whose own solve is 0.021 s); T per run within 0.04 % (median).
// coarser_control is the rule the reports quote (apps/bench_summary.cpp); the rest is internal to planner/solve.
#include <functional>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

// The control points of the next coarser level for K: K / 2, never fewer than `coarse`; 0 (none) when K is
// below 1.25 x coarse (the coarse solve would cost about what it saves) or coarse is 0.
int coarser_control(int num_control, int coarse);

// z for `fine` whose trajectory is the least-squares fit (positions, 8 points per fine span) of `other`, with
// other's duration; the boundary control points are fine's own (its start and goal states at that duration).
std::vector<double> refit_guess(const TrajectoryProblem& fine, const SplineTrajectory& other);

// A guess for a problem of any level (the same path, shaped to its basis).
using LevelGuess = std::function<std::vector<double>(const TrajectoryProblem&)>;

// solve_refined(problem, options, guess(problem)), but when coarser_control(K, coarse) names a level, that
// level is solved first (itself coarse to fine) and the fine solve starts from its refitted solution. When the
// coarse level fails, or the fine solve from it does, the problem is solved directly from guess(problem), so
// nothing is lost but time; the plan's notes say which happened, and its stats hold all the work done.
Plan solve_coarse_to_fine(const TrajectoryProblem& problem, const SolverOptions& options, int coarse,
                          const LevelGuess& guess);

}  // namespace knotspan
