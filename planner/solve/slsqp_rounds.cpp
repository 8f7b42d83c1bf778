#include "planner/solve/slsqp_rounds.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlopt.hpp>

#include "planner/solve/clearance_guard.hpp"
#include "planner/solve/dense_work.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/solver_bounds.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "planner/solve/sqp_driver.hpp"
#include "planner/solve/time_optimality.hpp"

namespace knotspan {

bool judge_round(RoundProgress& progress, double T, double violation, const DriverPolicy& policy) {
  const bool feasible = violation <= policy.round_feasible_tolerance;
  bool improved;
  if (feasible)
    improved = progress.last_violation > policy.round_feasible_tolerance ||
               T < progress.last_T * (1.0 - policy.round_min_shortening);
  else
    improved = violation < progress.last_violation * policy.round_violation_factor;
  progress.last_T = T;
  progress.last_violation = violation;
  progress.stalls = improved ? 0 : progress.stalls + 1;
  return feasible;
}

bool stalled(const RoundProgress& progress, bool feasible, const DriverPolicy& policy) {
  return progress.stalls >= (feasible ? policy.feasible_stall_rounds : policy.infeasible_stall_rounds);
}

std::vector<const std::vector<double>*> candidate_order(const std::vector<double>& end,
                                                        const std::vector<double>& best_acceptable,
                                                        const std::vector<double>& best_feasible, int t_index,
                                                        bool plain) {
  std::vector<const std::vector<double>*> candidates{&end};
  if (!plain)
    for (const std::vector<double>* c : {&best_acceptable, &best_feasible})
      if (!c->empty() && *c != end) candidates.push_back(c);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [t_index](const auto* a, const auto* b) { return (*a)[t_index] < (*b)[t_index]; });
  return candidates;
}

SolveOutcome choose_candidate(const TrajectoryProblem& problem,
                              const std::vector<const std::vector<double>*>& candidates,
                              const std::vector<double>& end, const DriverPolicy& policy,
                              const Deadline& deadline) {
  SolveOutcome out;
  Plan& plan = out.end;
  const int t = problem.t_index();
  Plan end_plan;
  for (const std::vector<double>* c : candidates) {
    SplineTrajectory traj = problem.trajectory(c->data());
    FeasibilityReport check = check_feasibility(problem, traj, deadline);
    if (c == &end) {
      end_plan.z = end;
      end_plan.trajectory = traj;
      end_plan.check = check;
    }
    if (check.success) {
      const bool close = (*c)[t] <= policy.fallback_slack * end[t];
      Plan& target = close ? plan : out.fallback;
      target.z = *c;
      target.trajectory = std::move(traj);
      target.check = std::move(check);
      target.success = true;
      target.success_loose = target.check.success_loose;
      out.has_fallback = !close;
      break;
    }
  }
  if (!plan.success) {
    plan.z = std::move(end_plan.z);
    plan.trajectory = std::move(end_plan.trajectory);
    plan.check = std::move(end_plan.check);
    plan.success_loose = plan.check.success_loose;
  }
  return out;
}

namespace {

// Rounds on stderr (KNOTSPAN_DEBUG_SLSQP set).
bool debug_rounds() {
  static const bool debug = std::getenv("KNOTSPAN_DEBUG_SLSQP") != nullptr;
  return debug;
}

// One SLSQP call from z with what is left of the budget; z is NLopt's answer afterwards. Sets the solver
// status (and solver_rows) in `stats` and returns NLopt's result (FAILURE when it threw).
nlopt::result run_round(SqpCallback& cb, const SolverBounds& bounds, const SolverOptions& o,
                        long evaluations_used, std::vector<double>& z, PlanStats& stats) {
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(bounds.lower.size()));
  opt.set_lower_bounds(bounds.lower);
  opt.set_upper_bounds(bounds.upper);
  opt.set_min_objective(SqpCallback::objective, &cb);
  opt.add_inequality_mconstraint(SqpCallback::constraints, &cb,
                                 std::vector<double>(cb.num_solver_rows(), o.constraint_tol));
  opt.set_maxeval(static_cast<int>(o.max_evaluations - evaluations_used));
  // NLopt reads a maxtime <= 0 as none; the callback stops at the deadline too (it is seen at evaluations).
  const double left_s = o.deadline.remaining_s();
  opt.set_maxtime(std::isfinite(left_s) ? std::max(left_s, 1e-6) : 0.0);
  opt.set_ftol_rel(o.ftol_rel);
  opt.set_xtol_rel(o.xtol_rel);
  stats.solver_rows = cb.num_solver_rows();
  double f = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(z, f);
    stats.solver_status = nlopt_result_to_string(static_cast<nlopt_result>(result));
  } catch (const nlopt::roundoff_limited&) {
    stats.solver_status = "ROUNDOFF_LIMITED";
  } catch (const nlopt::forced_stop&) {
    stats.solver_status = cb.converged()   ? "CONVERGED"
                          : cb.cancelled() ? "CANCELLED"
                          : cb.timed_out() ? "MAXTIME_REACHED"
                                           : "FORCED_STOP";
  } catch (const std::exception& e) {
    stats.solver_status = std::string("FAILURE: ") + e.what();
  }
  return result;
}

// NLopt hands back its best point within constraint_tol, which is often the initial guess while SLSQP
// approaches the limits from outside; resume from (and judge) SLSQP's own iterate instead.
void resume_from_iterate(const SqpCallback& cb, std::vector<double>& z) {
  if (cb.converged())
    z = cb.best_acceptable();
  else if (!cb.last_iterate().empty())
    z = cb.last_iterate();
}

// The run is over whatever the round achieved: converged, cancelled, non-finite, or out of budget.
bool run_is_over(const SqpCallback& cb, nlopt::result result) {
  return cb.converged() || cb.cancelled() || cb.timed_out() || !cb.nonfinite().empty() ||
         result == nlopt::MAXEVAL_REACHED || result == nlopt::MAXTIME_REACHED;
}

// Stuck infeasible, often with joint accelerations many times their limits and a T that SLSQP's
// linearisation will not stretch enough: re-time the iterate to its dynamic limits (its shape is kept) so the
// next round resumes from there. Returns false when that was one re-timing too many (z is re-timed still).
bool retime_stuck(const TrajectoryProblem& problem, const SolverOptions& o, const DriverPolicy& policy,
                  double T, std::vector<double>& z, RoundProgress& progress) {
  std::vector<double> retimed =
      time_scaled_guess(problem, z, policy.guess_limit_fraction, o.min_duration_s, o.max_duration_s);
  if (!(std::abs(retimed[problem.t_index()] - T) > policy.retime_min_change * T)) return true;
  z = std::move(retimed);
  progress.stalls = 0;
  ++progress.retimings;
  return progress.retimings <= policy.max_stuck_retimings;
}

// The SLSQP rounds from z (already within the bounds); z ends where the last round left it. Sets the
// solver status and rows in `stats`.
void run_rounds(const TrajectoryProblem& problem, const SolverOptions& o, const DriverPolicy& policy,
                const SolverBounds& bounds, ConstraintFunction& fn, SqpCallback& cb, std::vector<double>& z,
                PlanStats& stats) {
  stats.solver = solver_name(Solver::kSlsqp);
  stats.solver_status = "MAXTIME_REACHED";  // unless a round runs
  RoundProgress progress;
  for (int round = 0; round < policy.max_rounds; ++round) {
    const long used = fn.timers.evaluations;
    if (used >= o.max_evaluations || o.deadline.passed()) break;
    const nlopt::result result = run_round(cb, bounds, o, used, z, stats);
    if (debug_rounds())
      std::fprintf(stderr, "slsqp round %d ended: %s at T=%.4f, evals=%ld\n", round,
                   stats.solver_status.c_str(), z[problem.t_index()], fn.timers.evaluations);
    if (o.plain) break;  // NLopt's answer, as it stands
    resume_from_iterate(cb, z);
    if (run_is_over(cb, result)) break;
    cb.evaluate_at(z.data());
    const double violation = cb.last_worst();
    const double T = z[problem.t_index()];
    const bool feasible = judge_round(progress, T, violation, policy);
    if (!feasible && !retime_stuck(problem, o, policy, T, z, progress)) break;
    if (debug_rounds())
      std::fprintf(stderr, "slsqp round %d: %s T=%.4f violation=%.3g evals=%ld\n", round,
                   stats.solver_status.c_str(), T, violation, fn.timers.evaluations);
    if (stalled(progress, feasible, policy)) break;
  }
}

}  // namespace

Plan stopped_before_solving(const TrajectoryProblem& problem, const SolverOptions& o, std::vector<double> z,
                            Solver solver) {
  const SolverBounds bounds = solver_bounds(problem, o, o.bound_control_points && !o.plain);
  for (int i = 0; i < problem.num_z(); ++i) {
    if (!std::isfinite(z[i])) z[i] = 0.0;
    z[i] = std::clamp(z[i], bounds.lower[i], bounds.upper[i]);
  }
  Plan p;
  p.z = std::move(z);
  p.trajectory = problem.trajectory(p.z.data());
  p.check = check_feasibility(problem, p.trajectory, o.deadline);
  p.success = p.check.success;
  p.success_loose = p.check.success_loose;
  p.stats.solver = solver_name(solver);
  p.stats.solver_status = o.cancel && o.cancel->load() ? "CANCELLED" : "STOPPED";
  p.stats.attempts = 1;
  p.notes = problem.notes();
  if (p.success)
    p.timing = timing_margin(problem, p.z.data());
  else
    describe_failure(p);
  return p;
}

namespace {

// One SLSQP solve in rounds and its candidate choice, without the clearance guard.
SolveOutcome slsqp_outcome(const TrajectoryProblem& problem, const SolverOptions& o, std::vector<double> z) {
  const auto t0 = std::chrono::steady_clock::now();
  const DriverPolicy& policy = kDriverPolicy;
  SolveOutcome out;
  check_dense_work(problem, o);
  if (must_stop(o)) {
    out.end = stopped_before_solving(problem, o, std::move(z), Solver::kSlsqp);
    return out;
  }
  auto fn = make_constraint_function(o.method, problem, problem.solver_limits());
  fn->stop_by(o.deadline);
  const bool bounded = o.bound_control_points && !o.plain;
  const SolverBounds bounds = solver_bounds(problem, o, bounded);
  for (int i = 0; i < problem.num_z(); ++i) {
    if (!std::isfinite(z[i])) z[i] = 0.0;
    z[i] = std::clamp(z[i], bounds.lower[i], bounds.upper[i]);
  }

  SqpCallback cb(*fn, problem, o.skip_position_rows && bounded, o.cancel, !o.plain, o.deadline);
  PlanStats stats;
  run_rounds(problem, o, policy, bounds, *fn, cb, z, stats);

  const bool nonfinite = !cb.nonfinite().empty();
  if (!nonfinite)
    out = choose_candidate(
        problem, candidate_order(z, cb.best_acceptable(), cb.best_feasible(), problem.t_index(), o.plain), z,
        policy, o.deadline);
  Plan& plan = out.end;
  plan.stats = stats;
  if (nonfinite)
    plan.failure_reason = cb.nonfinite();
  else if (!plan.success)
    describe_failure(plan);
  plan.notes = problem.notes();
  // Against the limits this solve aimed at (a re-solve aims at tightened ones).
  if (!plan.z.empty() && !plan.check.timed_out) plan.timing = timing_margin(problem, plan.z.data());
  if (out.has_fallback) out.fallback.timing = timing_margin(problem, out.fallback.z.data());
  plan.stats.n_eval = fn->timers.evaluations;
  plan.stats.constraint_s = fn->timers.constraint_s;
  plan.stats.gradient_s = fn->timers.gradient_s;
  plan.stats.attempts = 1;
  set_wall_time(plan.stats, seconds_since(t0));
  if (out.has_fallback) {
    out.fallback.stats = plan.stats;
    out.fallback.notes = plan.notes;
  }
  return out;
}

// The clearance guard's re-solve of an SLSQP plan: SLSQP from `from` on `tighter`, its plan judged against
// `problem` (the true limits), with `problem`'s notes and timing, as the sqp's re-solve is.
Plan slsqp_guard_resolve(const TrajectoryProblem& problem, const SolverOptions& o, const TrajectoryProblem& tighter,
                         const Plan& from) {
  Plan q = chosen_plan(slsqp_outcome(tighter, o, from.z));
  q.check = check_feasibility(problem, q.trajectory, o.deadline);
  q.success = q.check.success;
  q.success_loose = q.check.success_loose;
  q.failure_reason.clear();
  if (!q.success) describe_failure(q);
  if (!q.z.empty() && !q.check.timed_out) q.timing = timing_margin(problem, q.z.data());
  q.notes = problem.notes();
  return q;
}

}  // namespace

SolveOutcome solve_outcome(const TrajectoryProblem& problem, const SolverOptions& given,
                           std::vector<double> z) {
  const SolverOptions o = stage_options(given);
  SolveOutcome out;
  // kAuto here (solve() called directly, no guess mode): the default mode's solver.
  if (resolved_solver(o.solver, GuessMode::kDefault) == Solver::kSqp) {  // its own loop; none of the SLSQP rounds
    out.end = solve_with_sqp(problem, o, std::move(z));
    return out;
  }
  out = slsqp_outcome(problem, o, std::move(z));
  if (o.plain) return out;  // NLopt's answer as it stands: no re-solve
  // The clearance guard of both solvers, on the plan this solve stands for: its end point when that passed,
  // else the passing fallback (which then carries all the work done).
  const auto re_solve = [&](const TrajectoryProblem& tighter, const Plan& from) {
    return slsqp_guard_resolve(problem, o, tighter, from);
  };
  if (out.has_fallback) {
    out.fallback = guard_clearance(problem, o, std::move(out.fallback), re_solve);
    out.end.stats = out.fallback.stats;
  } else {
    out.end = guard_clearance(problem, o, std::move(out.end), re_solve);
  }
  return out;
}

Plan chosen_plan(SolveOutcome r) {
  return r.end.success || !r.has_fallback ? std::move(r.end) : std::move(r.fallback);
}

Plan solve(const TrajectoryProblem& problem, const SolverOptions& o, std::vector<double> z) {
  return chosen_plan(solve_outcome(problem, o, std::move(z)));
}

}  // namespace knotspan
