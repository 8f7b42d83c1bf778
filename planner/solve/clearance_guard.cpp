#include "planner/solve/clearance_guard.hpp"

#include <optional>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/refinement.hpp"

namespace knotspan {

namespace {

// Clearance beyond the required one, anywhere on the plan (planning samples and the 10x re-sampling).
double clearance_excess(const TrajectoryProblem& problem, const Plan& p) {
  return p.check.min_clearance_m - problem.options().safety_margin_m;
}

double guard_floor_m(const TrajectoryProblem& problem, const DriverPolicy& policy) {
  return policy.guard_min_clearance_share * problem.options().solver_clearance_margin_m;
}

}  // namespace

double guard_shortfall_m(const TrajectoryProblem& problem, const Plan& p, const DriverPolicy& policy) {
  if (!p.success) return 0.0;
  const double shortfall = guard_floor_m(problem, policy) - clearance_excess(problem, p);
  return shortfall > 0.0 ? shortfall : 0.0;  // NaN: not short (a NaN plan does not pass the verdict anyway)
}

Plan guard_clearance(const TrajectoryProblem& problem, const SolverOptions& o, Plan p,
                     const GuardReSolve& re_solve) {
  const DriverPolicy& policy = kDriverPolicy;
  const double shortfall = guard_shortfall_m(problem, p, policy);
  if (!(shortfall > 0.0)) return p;
  const double excess = clearance_excess(problem, p);
  ProblemOptions tight = problem.options();
  tight.solver_clearance_margin_m += policy.refine_miss_factor * shortfall + policy.refine_clearance_extra_m;
  // The re-solve may in turn miss a limit slightly between samples (the path moved): repaired as
  // refinement.cpp repairs any solve, on top of the raised margin.
  Plan last = p;
  for (int round = 0; round <= policy.refinement_rounds; ++round) {
    if (must_stop(o)) break;
    const TrajectoryProblem tighter(problem.robot(), problem.scene(), problem.start(), problem.goal(), tight);
    Plan q = re_solve(tighter, last);
    add_earlier_work(q.stats, last.stats);
    last = std::move(q);
    if (last.success) break;
    const std::optional<ProblemOptions> next = tightened_options(tight, last.check.worst, policy);
    if (!next) break;
    tight = *next;
  }
  if (last.success && clearance_excess(problem, last) > excess) return last;
  p.stats = last.stats;  // all the work done
  return p;
}

}  // namespace knotspan
