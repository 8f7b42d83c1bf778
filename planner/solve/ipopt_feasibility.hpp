#pragma once
// A point that meets every row of a problem, found by IPOPT's interior-point method (Debian's
// coinor-libipopt) from a guess the sqp could not solve. Internal to planner/solve (restoration.hpp uses it).
//
// Why IPOPT, and why only here: from the paper protocol's random guesses the sqp's elastic steps can end at
// a local minimum of the violation (a link deep inside an obstacle in the last knot span, control points on
// their bounds). An interior-point method moves every row at once along a barrier-smoothed path and keeps
// the control points off their bounds, and from the same guesses it reaches points that meet every row. It
// costs 0.5-12 s a call (IPOPT 3.11's MUMPS solves, not the evaluations), so it is a restoration, never the
// solver.
//
// What IPOPT is given: the sqp's NLP (min T, the same bounds and rows) with each constraint's rows reduced to
// their worst sample per knot span (spdup3's reduction). Measured on the 20 runs of the paper protocol's seed
// 1 the sqp finds no plan for (2026-12-18): on every sample's rows, 300 iterations took ~25 s a run and ended at
// 7 plans; on the reduced rows an iteration is ~10x cheaper, and stopping at the first point that meets every
// sample's row, with the sqp finishing from there, 1000 iterations gave 15 plans (300: fewer points found). It
// stops there because the sqp, not IPOPT, makes that point time-optimal (IPOPT spent half its iterations on it).
#include <string>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/request/plan_options.hpp"

namespace knotspan {

struct FeasibilitySearch {
  bool found = false;        // z meets every row at every sample (within the acceptance tolerances)
  std::vector<double> z;     // that point, or the last iterate when none was found
  int iterations = 0;        // IPOPT iterations
  int evaluations = 0;       // constraint evaluations (every sample's rows)
  double seconds = 0.0;
  std::string status;        // "FOUND" or why IPOPT stopped without such a point
};

// IPOPT from z0 on `problem` within options.time_limit_s (and options.cancel), at most `max_iterations`.
// Thread-safe: the calls are serialised (the sequential MUMPS that Debian's IPOPT uses is not re-entrant).
FeasibilitySearch find_feasible_point(const TrajectoryProblem& problem, const SolverOptions& options,
                                      const std::vector<double>& z0, int max_iterations);

}  // namespace knotspan
