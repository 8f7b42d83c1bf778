#pragma once
// One solve by NLopt's SLSQP in rounds (or by planner/sqp, which has its own loop): SLSQP often stops on its
// ftol/xtol test after a tiny line-search step, far from the optimum (its quasi-Newton Hessian has gone
// stale). Restarting from where it stopped resets that model; the rounds go on while one still improves
// (shorter T when feasible, smaller violation when not) and the budget lasts, stuck infeasible iterates are
// re-timed to their dynamic limits, and the plan is chosen among the points SLSQP passed. Internal to
// planner/solve (the public entry is planner.hpp).
#include <limits>
#include <vector>

#include "planner/solve/driver_policy.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

// What one solve found: the plan at its shortest good point (`end`, judged by the verdict) and, when that
// point missed the verdict between samples, a clearly longer point that passed (`fallback`). Callers first
// try to repair `end` (solve_refined) and keep the fallback otherwise.
struct SolveOutcome {
  Plan end;
  Plan fallback;
  bool has_fallback = false;
};

SolveOutcome solve_outcome(const TrajectoryProblem& problem, const SolverOptions& options,
                           std::vector<double> z);

// The plan of a solve asked for after its deadline passed (or its cancellation): z within the solver's bounds
// as it is, judged in the deadline's grace, and no solver set up (at the largest sizes that alone is a
// fraction of a second). Both solvers' solves start with it.
Plan stopped_before_solving(const TrajectoryProblem& problem, const SolverOptions& options,
                            std::vector<double> z, Solver solver);

// The plan an outcome stands for when there is no repair: its end point when that passed (or there is no
// fallback), else the fallback.
Plan chosen_plan(SolveOutcome outcome);

// How the rounds are going: the last round's T and worst row, rounds in a row without progress, re-timings.
struct RoundProgress {
  double last_T = std::numeric_limits<double>::infinity();
  double last_violation = std::numeric_limits<double>::infinity();
  int stalls = 0;
  int retimings = 0;
};

// Judges a round that ended at duration T with worst row `violation` and records it in `progress`; returns
// whether the round is feasible (within the round tolerance).
bool judge_round(RoundProgress& progress, double T, double violation, const DriverPolicy& policy);

// Enough rounds without progress to stop.
bool stalled(const RoundProgress& progress, bool feasible, const DriverPolicy& policy);

// The points a plan may come from, shortest first: where SLSQP ended (`end`) and, outside the plain protocol,
// the shortest acceptable and the shortest feasible point seen when they exist and differ from it (SLSQP's
// last iterate is not always its best). Equal durations keep that order.
std::vector<const std::vector<double>*> candidate_order(const std::vector<double>& end,
                                                        const std::vector<double>& best_acceptable,
                                                        const std::vector<double>& best_feasible, int t_index,
                                                        bool plain);

// The first of `candidates` (shortest first; `end` among them) that passes the verdict is the plan when it
// is at most policy.fallback_slack longer than `end`; otherwise it is kept as the fallback and the plan is
// `end` with its miss. Sets z, trajectory, check and success of the plans; stats, notes, timing and
// failure_reason are left to the caller. The verdicts stop at the deadline's grace end (check_feasibility).
SolveOutcome choose_candidate(const TrajectoryProblem& problem,
                              const std::vector<const std::vector<double>*>& candidates,
                              const std::vector<double>& end, const DriverPolicy& policy,
                              const Deadline& deadline = {});

}  // namespace knotspan
