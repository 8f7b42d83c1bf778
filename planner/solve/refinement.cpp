#include "planner/solve/refinement.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include "planner/solve/dense_work.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/slsqp_rounds.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "planner/solve/time_optimality.hpp"
#include "planner/sqp/sqp_solver.hpp"

namespace knotspan {

std::optional<ProblemOptions> tightened_options(const ProblemOptions& base, const WorstConstraint& w,
                                                const DriverPolicy& policy) {
  ProblemOptions tight = base;
  if (w.is_clearance) {
    const double deficit = base.safety_margin_m - w.value;
    if (!(w.value > -policy.refine_max_penetration_m)) return std::nullopt;
    tight.solver_clearance_margin_m += policy.refine_miss_factor * std::max(deficit, 0.0) +
                                       policy.refine_clearance_extra_m + kAcceptClearance_m;
  } else {
    if (!(w.value > 0.0 && w.value < policy.refine_max_overshoot)) return std::nullopt;
    // Tighter by more than the acceptance slack, or the re-solve lands where it was.
    tight.solver_limit_scale =
        std::max(policy.refine_min_limit_scale,
                 tight.solver_limit_scale * (1.0 - policy.refine_miss_factor * w.value - kAcceptNormalised) -
                     policy.refine_scale_extra);
  }
  return tight;
}

namespace {

// The same path, faster: when the re-timed point passes it replaces the plan (a plan in its own right).
// Returns the re-timed point, or nothing when re-timing would not shorten the plan.
std::vector<double> retime_to_binding(const TrajectoryProblem& problem, const SolverOptions& options,
                                      const DriverPolicy& policy, Plan& plan) {
  const int t = problem.t_index();
  std::vector<double> z =
      time_scaled_guess(problem, plan.z, 1.0 - policy.binding_accept_share * kAcceptNormalised,
                        options.min_duration_s, options.max_duration_s);
  if (!(z[t] < plan.z[t] * (1.0 - policy.retime_min_shortening))) return {};
  SplineTrajectory traj = problem.trajectory(z.data());
  FeasibilityReport check = check_feasibility(problem, traj, options.deadline);
  if (check.success) {
    plan.z = z;
    plan.trajectory = std::move(traj);
    plan.check = std::move(check);
    plan.success_loose = plan.check.success_loose;
    plan.timing = timing_margin(problem, z.data());
  }
  return z;
}

// A time-optimal plan has a binding duration-dependent row (time_optimality.hpp). A successful plan without
// one (SLSQP stalled, or only a slow candidate passed) is re-timed to the binding limit, just inside the
// acceptance slack, and solved on from there; the result replaces it only if it passes and is shorter.
Plan bind_timing(const TrajectoryProblem& problem, const SolverOptions& options, Plan p) {
  const DriverPolicy& policy = kDriverPolicy;
  auto slack = [&](const Plan& plan) { return plan.success && !is_binding(plan.timing, kAcceptNormalised); };
  for (int k = 0; k < policy.max_slack_retimings && slack(p); ++k) {
    if (must_stop(options)) break;
    std::vector<double> z = retime_to_binding(problem, options, policy, p);
    if (z.empty()) break;
    // Solving on from there may find a shorter plan (a different path).
    Plan q = solve(problem, options, std::move(z));
    PlanStats work = p.stats;
    add_solve(work, q.stats);
    add_wall_time(work, q.stats);
    const bool better = q.success && q.trajectory.duration < p.trajectory.duration;
    if (better) p = std::move(q);
    p.stats = work;
    if (!better) break;
  }
  // The last re-solve may have ended slack too (a verdict more: not begun once the deadline has passed).
  if (slack(p) && !must_stop(options)) retime_to_binding(problem, options, policy, p);
  return p;
}

// The verdict on a plan solved on a modified problem (tighter limits, denser samples) is the original's.
void judge_against(const TrajectoryProblem& problem, Plan& q, const Deadline& deadline) {
  q.check = check_feasibility(problem, q.trajectory, deadline);
  q.success = q.check.success;
  q.success_loose = q.check.success_loose;
  if (q.success) q.failure_reason.clear();
  if (q.check.timed_out) describe_failure(q);
}

// Acceptable at the planning samples, but through an obstacle between two of them, deeper than a raised
// clearance margin can repair (driver_policy.hpp, tunnel_sample_factor).
bool tunnels(const Plan& p, const DriverPolicy& policy) {
  return !p.success && p.check.success_loose && p.check.worst.is_clearance &&
         p.check.worst.value < -policy.refine_max_penetration_m;
}

// The samples per span of the denser re-solve: tunnel_sample_factor x the problem's, at most the bound.
int denser_samples(const TrajectoryProblem& problem, const DriverPolicy& policy) {
  return std::min(problem.options().samples_per_span * policy.tunnel_sample_factor, kMaxSamplesPerSpan);
}

ProblemOptions denser_options(const TrajectoryProblem& problem, const DriverPolicy& policy) {
  ProblemOptions dense = problem.options();
  dense.samples_per_span = denser_samples(problem, policy);
  return dense;
}

// Why the denser re-solve cannot be made (empty: it can): the samples per span are at their bound already,
// or the solver could not take the denser problem within its dense-work bounds (dense_work.hpp).
std::string denser_blocked(const TrajectoryProblem& problem, const SolverOptions& options,
                           const DriverPolicy& policy) {
  if (denser_samples(problem, policy) <= problem.options().samples_per_span)
    return std::to_string(problem.options().samples_per_span) +
           " samples per span is the largest supported (kMaxSamplesPerSpan)";
  const TrajectoryProblem denser(problem.robot(), problem.scene(), problem.start(), problem.goal(),
                                 denser_options(problem, policy));
  return dense_work_excess(denser, options);
}

// The plan `p` solved again from `from` (`origin` says which point that is) with denser_samples() per span,
// judged against `problem`: the denser plan if it passes (said in its notes), or if it
// misses only as slightly as the refinement rounds repair (p's tunnel they cannot), else p with the work of
// both.
Plan solve_denser(const TrajectoryProblem& problem, const SolverOptions& options, const std::vector<double>& from,
                  const char* origin, const DriverPolicy& policy, Plan p) {
  const ProblemOptions dense = denser_options(problem, policy);
  const TrajectoryProblem denser(problem.robot(), problem.scene(), problem.start(), problem.goal(), dense);
  Plan q = chosen_plan(solve_outcome(denser, options, from));
  judge_against(problem, q, options.deadline);
  add_earlier_work(q.stats, p.stats);
  const WorstConstraint& w = p.check.worst;
  const std::string why = "re-solved with " + std::to_string(dense.samples_per_span) + " samples per span from " +
                          origin + ": at " +
                          std::to_string(problem.options().samples_per_span) + " the plan " +
                          (w.is_clearance ? "went through " + w.obstacle : "missed " + w.name) +
                          " between samples (" + w.name + " " + std::to_string(w.value) +
                          (w.is_clearance ? " m)" : ")");
  if (!q.success && !tightened_options(problem.options(), q.check.worst, policy)) {
    p.stats = q.stats;  // all the work done
    p.notes.push_back(why + "; that solve found no plan either (" + q.stats.solver_status + ", worst " +
                      q.check.worst.name + " " + std::to_string(q.check.worst.value) + "), so this is the first plan");
    return p;
  }
  q.timing = timing_margin(problem, q.z.data());
  if (q.sqp_warm) {
    // The active set numbers the denser problem's rows; a replan() of `problem` keeps only the model (one
    // per knot span, the same at any sampling).
    auto warm = std::make_shared<sqp::SqpWarmStart>(*q.sqp_warm);
    warm->active.clear();
    q.sqp_warm = std::move(warm);
  }
  q.notes = problem.notes();
  q.notes.push_back(why + (q.success ? std::string()
                               : "; that plan misses " + q.check.worst.name + " by " +
                                     std::to_string(q.check.worst.value) + " and is refined from there"));
  return q;
}

}  // namespace

Plan solve_refined(const TrajectoryProblem& problem, const SolverOptions& given, std::vector<double> z0) {
  const SolverOptions options = stage_options(given);  // the re-solves share its deadline
  const DriverPolicy& policy = kDriverPolicy;
  const std::vector<double> guess = z0;
  SolveOutcome first = solve_outcome(problem, options, std::move(z0));
  Plan p = std::move(first.end);
  const auto cancelled = [&] { return options.cancel && options.cancel->load(); };
  const auto budget_left = [&] { return !options.deadline.passed(); };
  // Whether the denser re-solve can be made; if not, the plan's notes say why.
  const auto denser_allowed = [&](Plan& plan) {
    const std::string why = denser_blocked(problem, options, policy);
    if (!why.empty()) plan.notes.push_back("not re-solved with denser samples: " + why);
    return why.empty();
  };
  bool denser = false;
  if (!options.plain && tunnels(p, policy) && policy.tunnel_sample_factor > 1 && !cancelled()) {
    // From the guess: a re-solve from the plan would start inside the obstacle it tunnels through.
    denser = true;
    if (budget_left() && denser_allowed(p))
      p = solve_denser(problem, options, guess, "its guess", policy, std::move(p));
  }
  // (Both solvers: the rows hold at the samples only, so either can end slightly over a limit between them.)
  const auto refine = [&] {
    for (int round = 0; round < policy.refinement_rounds && !options.plain && !p.success && p.check.finite &&
                        !p.z.empty() && !cancelled();
         ++round) {
      if (!budget_left()) break;
      const std::optional<ProblemOptions> tight = tightened_options(problem.options(), p.check.worst, policy);
      if (!tight) break;
      TrajectoryProblem tighter(problem.robot(), problem.scene(), problem.start(), problem.goal(), *tight);
      Plan q = solve(tighter, options, p.z);
      judge_against(problem, q, options.deadline);
      add_earlier_work(q.stats, p.stats);
      q.notes = p.notes;  // the problem's, and how the plan refined came about
      p = std::move(q);
    }
  };
  refine();
  // Still acceptable at every sample but not between them after the rounds: the samples are too far apart for
  // this motion (seen at 5 samples per span, where a clearance missed by millimetres between samples moves
  // with every re-solve). Solved once more at denser samples and refined: first from the plan itself, which
  // the denser rows find next to a solution (paper protocol, sqp, 6 x 192 runs: 2 plans more, none fewer),
  // then, if that finds no plan, from the guess, as a tunnel is (another path).
  if (!options.plain && !denser && !p.success && p.check.finite && p.check.success_loose &&
      policy.tunnel_sample_factor > 1 && !cancelled() && budget_left() && denser_allowed(p)) {
    Plan missed = p;  // kept for the re-solve from the guess; its z is the start of the first re-solve
    p = solve_denser(problem, options, missed.z, "that plan", policy, std::move(p));
    refine();
    if (!p.success && !cancelled() && budget_left()) {
      missed.stats = p.stats;  // all the work done
      missed.notes.push_back("a re-solve with " + std::to_string(denser_samples(problem, policy)) +
                             " samples per span from that plan found no plan (" + p.stats.solver_status +
                             ")");
      p = solve_denser(problem, options, guess, "its guess", policy, std::move(missed));
      refine();
    }
  }
  if (first.has_fallback && !(p.success && p.trajectory.duration < first.fallback.trajectory.duration)) {
    first.fallback.stats = p.stats;  // all the work done
    p = std::move(first.fallback);
  }
  if (options.plain) return p;
  return bind_timing(problem, options, std::move(p));
}

}  // namespace knotspan
