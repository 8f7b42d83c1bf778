#pragma once
// The between-sample clearance guard of both solvers. Either converges with many sample rows at the solver
// clearance margin at once, and a link sweeping past an edge between two of them can then dip to within a
// tracking error of it while the plan still passes the verdict (UR10e bookshelf task 6 with the sqp: 0.04 mm;
// kitchen task 2 with SLSQP from a paper guess: 0.065 mm at 10x re-sampling, 0.032 mm at 1000x; MuJoCo
// reported both touches). A plan that passes the verdict but keeps less than
// DriverPolicy::guard_min_clearance_share of the solver clearance margin anywhere (planning samples and the
// verdict's re-sampling) is re-solved from where it ended with the margin raised by refine_miss_factor x the
// shortfall + refine_clearance_extra_m (and repaired as refinement.cpp repairs any solve if it then misses a
// limit slightly between samples); the re-solve replaces it only if it passes and keeps more clearance.
// Internal to planner/solve.
#include <functional>

#include "planner/solve/driver_policy.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

// One solve of `tighter` (the guarded problem with a raised clearance margin) from `from`'s end point, by the
// solver that made `from`, its verdict the guarded problem's (true limits). The guard adds the earlier work.
using GuardReSolve = std::function<Plan(const TrajectoryProblem& tighter, const Plan& from)>;

// How far `p` falls short of the clearance the guard asks for (metres; <= 0: not short, or not a success).
double guard_shortfall_m(const TrajectoryProblem& problem, const Plan& p, const DriverPolicy& policy);

// `p`, or its re-solve when that passes with more clearance; the returned plan carries the work of both.
Plan guard_clearance(const TrajectoryProblem& problem, const SolverOptions& options, Plan p,
                     const GuardReSolve& re_solve);

}  // namespace knotspan
