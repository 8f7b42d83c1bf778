#include "planner/solve/planner.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <nlopt.hpp>
#include <thread>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/path_search.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "planner/solve/sqp_driver.hpp"
#include "planner/solve/time_optimality.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

// Violation of the solver rows below which a round counts as feasible (normalised rows; metres for
// clearances, against a solver margin of 1.5 mm).
constexpr double kRoundFeasibleTolerance = 1e-3;

// Share of the solver's dynamic limits an initial guess is timed to use.
constexpr double kGuessLimitFraction = 0.97;

// Independent random stream per attempt (splitmix64 of the seed and the attempt index).
std::uint64_t attempt_seed(std::uint64_t seed, int attempt) {
  std::uint64_t x = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(attempt + 1);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

namespace {

// What one SLSQP run found: the plan at its shortest good point (`end`, judged by the verdict) and, when
// that point missed the verdict between samples, a clearly longer point that passed (`fallback`). Callers
// first try to repair `end` (solve_refined) and keep the fallback otherwise.
struct Outcome {
  Plan end;
  Plan fallback;
  bool has_fallback = false;
};

// A passing point at most this much longer than where SLSQP ended is simply taken.
constexpr double kFallbackSlack = 1.02;

// Re-timings of a successful plan whose duration-dependent rows are all slack (each solves on from there).
constexpr int kMaxSlackRetimings = 2;

Outcome solve_outcome(const TrajectoryProblem& problem, const SolverOptions& o, std::vector<double> z) {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome out;
  if (o.solver == Solver::kSqp) {  // its own loop; none of the SLSQP rounds below
    out.end = solve_with_sqp(problem, o, std::move(z));
    return out;
  }
  const int nz = problem.num_z();
  auto fn = make_constraint_function(o.method, problem, problem.solver_limits());

  std::vector<double> lower(nz, -HUGE_VAL), upper(nz, HUGE_VAL);
  const bool bounded = o.bound_control_points && !o.plain;
  if (bounded)
    for (int j = 0; j < problem.dof(); ++j)
      for (int k = 3; k <= problem.basis().num_control() - 4; ++k) {
        lower[problem.z_index(j, k)] = problem.solver_limits().q_lower[j];
        upper[problem.z_index(j, k)] = problem.solver_limits().q_upper[j];
      }
  lower[problem.t_index()] = o.min_duration_s;
  upper[problem.t_index()] = o.max_duration_s;
  for (int i = 0; i < nz; ++i) {
    if (!std::isfinite(z[i])) z[i] = 0.0;
    z[i] = std::clamp(z[i], lower[i], upper[i]);
  }

  Plan plan;
  SqpCallback cb(*fn, problem, o.skip_position_rows && bounded, o.cancel, !o.plain);
  // SLSQP often stops on its ftol/xtol test after a tiny line-search step, far from the optimum (its
  // quasi-Newton Hessian has gone stale). Restarting from where it stopped resets that model; keep restarting
  // while a round still improves (shorter T when feasible, smaller violation when not) and the budget lasts.
  plan.stats.solver_status = "MAXTIME_REACHED";  // unless a round runs
  double last_T = std::numeric_limits<double>::infinity(),
         last_violation = std::numeric_limits<double>::infinity();
  int stalls = 0, retimings = 0;
  static const bool debug = std::getenv("KNOTSPAN_DEBUG_SLSQP") != nullptr;  // rounds on stderr
  for (int round = 0; round < 12; ++round) {
    const long used = fn->timers.evaluations;
    const double elapsed = seconds_since(t0);
    if (used >= o.max_evaluations || elapsed >= o.time_limit_s) break;
    nlopt::opt opt(nlopt::LD_SLSQP, nz);
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(SqpCallback::objective, &cb);
    opt.add_inequality_mconstraint(SqpCallback::constraints, &cb,
                                   std::vector<double>(cb.num_solver_rows(), o.constraint_tol));
    opt.set_maxeval(static_cast<int>(o.max_evaluations - used));
    opt.set_maxtime(o.time_limit_s - elapsed);
    opt.set_ftol_rel(o.ftol_rel);
    opt.set_xtol_rel(o.xtol_rel);
    plan.stats.solver_rows = cb.num_solver_rows();
    double f = 0.0;
    nlopt::result result = nlopt::FAILURE;
    try {
      result = opt.optimize(z, f);
      plan.stats.solver_status = nlopt_result_to_string(static_cast<nlopt_result>(result));
    } catch (const nlopt::roundoff_limited&) {
      plan.stats.solver_status = "ROUNDOFF_LIMITED";
    } catch (const nlopt::forced_stop&) {
      plan.stats.solver_status = cb.converged() ? "CONVERGED" : cb.cancelled() ? "CANCELLED" : "FORCED_STOP";
    } catch (const std::exception& e) {
      plan.stats.solver_status = std::string("FAILURE: ") + e.what();
    }
    if (debug)
      std::fprintf(stderr, "slsqp round %d ended: %s at T=%.4f, evals=%ld\n", round,
                   plan.stats.solver_status.c_str(), z[problem.t_index()], fn->timers.evaluations);
    // NLopt hands back its best point within constraint_tol, which is often the initial guess while SLSQP
    // approaches the limits from outside; resume from (and judge) SLSQP's own iterate instead.
    if (o.plain) break;  // NLopt's answer, as it stands
    if (cb.converged())
      z = cb.best_acceptable();
    else if (!cb.last_iterate().empty())
      z = cb.last_iterate();
    if (cb.converged() || cb.cancelled() || !cb.nonfinite().empty() || result == nlopt::MAXEVAL_REACHED ||
        result == nlopt::MAXTIME_REACHED)
      break;
    cb.evaluate_at(z.data());
    const double violation = cb.last_worst();
    const double T = z[problem.t_index()];
    // SLSQP ends "converged" with violations of ~1e-4 of the tightened solver limits; that is well inside the
    // true limits, so another round would only burn evaluations.
    const bool feasible = violation <= kRoundFeasibleTolerance;
    bool improved;
    if (feasible)
      improved = last_violation > kRoundFeasibleTolerance || T < last_T * (1.0 - 1e-4);
    else
      improved = violation < last_violation * 0.9;
    last_T = T;
    last_violation = violation;
    stalls = improved ? 0 : stalls + 1;
    // Stuck infeasible, often with joint accelerations many times their limits and a T that SLSQP's
    // linearisation will not stretch enough: re-time the iterate to its dynamic limits (its shape is kept)
    // and resume.
    if (!feasible) {
      std::vector<double> retimed =
          time_scaled_guess(problem, z, kGuessLimitFraction, o.min_duration_s, o.max_duration_s);
      if (std::abs(retimed[problem.t_index()] - T) > 0.01 * T) {
        z = std::move(retimed);
        stalls = 0;
        ++retimings;
        if (retimings > 3) break;
      }
    }
    if (debug)
      std::fprintf(stderr, "slsqp round %d: %s T=%.4f violation=%.3g evals=%ld\n", round,
                   plan.stats.solver_status.c_str(), T, violation, fn->timers.evaluations);
    if (stalls >= (feasible ? 1 : 2)) break;
  }
  if (!cb.nonfinite().empty()) {
    plan.failure_reason = cb.nonfinite();
  } else {
    // Candidates, shortest first: where SLSQP ended, the shortest acceptable and the shortest feasible
    // point seen (SLSQP's last iterate is not always its best). The first that passes the verdict is the
    // plan when it is not clearly longer than where SLSQP ended; otherwise it is kept as the fallback and
    // the end point (with its miss) is reported for repair.
    std::vector<const std::vector<double>*> candidates{&z};
    if (!o.plain)
      for (const std::vector<double>* c : {&cb.best_acceptable(), &cb.best_feasible()})
        if (!c->empty() && *c != z) candidates.push_back(c);
    const int t = problem.t_index();
    std::stable_sort(candidates.begin(), candidates.end(),
                     [t](const auto* a, const auto* b) { return (*a)[t] < (*b)[t]; });
    Plan end_plan;
    for (const std::vector<double>* c : candidates) {
      SplineTrajectory traj = problem.trajectory(c->data());
      FeasibilityReport check = check_feasibility(problem, traj);
      if (c == &z) {
        end_plan.z = z;
        end_plan.trajectory = traj;
        end_plan.check = check;
      }
      if (check.success) {
        const bool close = (*c)[t] <= kFallbackSlack * z[t];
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
      describe_failure(plan);
    }
  }
  plan.notes = problem.notes();
  // Against the limits this solve aimed at (a re-solve aims at tightened ones).
  if (!plan.z.empty()) plan.timing = timing_margin(problem, plan.z.data());
  if (out.has_fallback) out.fallback.timing = timing_margin(problem, out.fallback.z.data());
  plan.stats.n_eval = fn->timers.evaluations;
  plan.stats.constraint_s = fn->timers.constraint_s;
  plan.stats.gradient_s = fn->timers.gradient_s;
  plan.stats.attempts = 1;
  plan.stats.compute_s = seconds_since(t0);
  plan.stats.solver_s = std::max(0.0, plan.stats.compute_s - plan.stats.constraint_s - plan.stats.gradient_s);
  if (out.has_fallback) {
    out.fallback.stats = plan.stats;
    out.fallback.notes = plan.notes;
  }
  out.end = std::move(plan);
  return out;
}

}  // namespace

Plan solve(const TrajectoryProblem& problem, const SolverOptions& o, std::vector<double> z) {
  Outcome r = solve_outcome(problem, o, std::move(z));
  return r.end.success || !r.has_fallback ? std::move(r.end) : std::move(r.fallback);
}

namespace {
void accumulate(PlanStats& total, const PlanStats& s) {
  total.n_eval += s.n_eval;
  total.constraint_s += s.constraint_s;
  total.gradient_s += s.gradient_s;
  total.qp_s += s.qp_s;
  total.sqp_iterations += s.sqp_iterations;
  total.qp_iterations += s.qp_iterations;
  total.attempts += s.attempts;
  total.solver_status = s.solver_status;
  total.solver_rows = std::max(total.solver_rows, s.solver_rows);
}
}  // namespace

namespace {

// A time-optimal plan has a binding duration-dependent row (time_optimality.hpp). A successful plan without
// one (SLSQP stalled, or only a slow candidate passed) is re-timed to the binding limit, just inside the
// acceptance slack, and solved on from there; the result replaces it only if it passes and is shorter.
Plan bind_timing(const TrajectoryProblem& problem, const SolverOptions& options, Plan p) {
  const auto t0 = std::chrono::steady_clock::now();
  const int t = problem.t_index();
  // The same path, faster: when the re-timed point passes it is a plan in its own right. Returns the point.
  auto retime = [&](Plan& plan) {
    std::vector<double> z = time_scaled_guess(problem, plan.z, 1.0 - 0.5 * kAcceptNormalised,
                                              options.min_duration_s, options.max_duration_s);
    if (!(z[t] < plan.z[t] * (1.0 - 1e-4))) return std::vector<double>{};
    SplineTrajectory traj = problem.trajectory(z.data());
    FeasibilityReport check = check_feasibility(problem, traj);
    if (check.success) {
      plan.z = z;
      plan.trajectory = std::move(traj);
      plan.check = std::move(check);
      plan.success_loose = plan.check.success_loose;
      plan.timing = timing_margin(problem, z.data());
    }
    return z;
  };
  auto slack = [&](const Plan& plan) { return plan.success && !is_binding(plan.timing, kAcceptNormalised); };
  for (int k = 0; k < kMaxSlackRetimings && slack(p); ++k) {
    SolverOptions remaining = options;
    remaining.time_limit_s = options.time_limit_s - seconds_since(t0);
    if (remaining.time_limit_s <= 0.0 || (options.cancel && options.cancel->load())) break;
    std::vector<double> z = retime(p);
    if (z.empty()) break;
    // Solving on from there may find a shorter plan (a different path).
    Outcome next = solve_outcome(problem, remaining, std::move(z));
    Plan q = next.end.success || !next.has_fallback ? std::move(next.end) : std::move(next.fallback);
    PlanStats work = p.stats;
    accumulate(work, q.stats);
    work.compute_s = p.stats.compute_s + q.stats.compute_s;
    work.solver_s = p.stats.solver_s + q.stats.solver_s;
    const bool better = q.success && q.trajectory.duration < p.trajectory.duration;
    if (better) p = std::move(q);
    p.stats = work;
    if (!better) break;
  }
  if (slack(p)) retime(p);  // the last re-solve may have ended slack too
  return p;
}

// A plan that misses the true limits only between samples, and only slightly, is re-solved from where it
// ended against limits tightened by twice the overshoot (or a clearance margin grown by twice the deficit);
// the result is judged against the original problem.
Plan solve_refined(const TrajectoryProblem& problem, const SolverOptions& options, std::vector<double> z0) {
  const auto t0 = std::chrono::steady_clock::now();
  Outcome first = solve_outcome(problem, options, std::move(z0));
  Plan p = std::move(first.end);
  SolverOptions remaining = options;  // the re-solves share the one time budget
  // (Both solvers: the rows hold at the samples only, so either can end slightly over a limit between them.)
  for (int round = 0; round < 2 && !options.plain && !p.success && p.check.finite && !p.z.empty() &&
                      !(options.cancel && options.cancel->load());
       ++round) {
    remaining.time_limit_s = options.time_limit_s - seconds_since(t0);
    if (remaining.time_limit_s <= 0.0) break;
    const WorstConstraint& w = p.check.worst;
    ProblemOptions tight = problem.options();
    if (w.is_clearance) {
      const double deficit = problem.options().safety_margin_m - w.value;
      if (!(w.value > -0.05)) break;
      tight.solver_clearance_margin_m += 2.0 * std::max(deficit, 0.0) + 0.0005 + kAcceptClearance_m;
    } else {
      if (!(w.value > 0.0 && w.value < 0.05)) break;
      // Tighter by more than the acceptance slack, or the re-solve lands where it was.
      tight.solver_limit_scale =
          std::max(0.5, tight.solver_limit_scale * (1.0 - 2.0 * w.value - kAcceptNormalised) - 0.002);
    }
    TrajectoryProblem tighter(problem.robot(), problem.scene(), problem.start(), problem.goal(), tight);
    Plan q = solve(tighter, remaining, p.z);
    q.check = check_feasibility(problem, q.trajectory);
    q.success = q.check.success;
    q.success_loose = q.check.success_loose;
    if (q.success) q.failure_reason.clear();
    q.stats.n_eval += p.stats.n_eval;
    q.stats.constraint_s += p.stats.constraint_s;
    q.stats.gradient_s += p.stats.gradient_s;
    q.stats.qp_s += p.stats.qp_s;
    q.stats.compute_s += p.stats.compute_s;
    q.stats.solver_s += p.stats.solver_s;
    q.notes = problem.notes();
    p = std::move(q);
  }
  if (first.has_fallback && !(p.success && p.trajectory.duration < first.fallback.trajectory.duration)) {
    first.fallback.stats = p.stats;  // all the work done
    p = std::move(first.fallback);
  }
  if (options.plain) return p;
  remaining.time_limit_s = options.time_limit_s - seconds_since(t0);
  return bind_timing(problem, remaining, std::move(p));
}

}  // namespace

Plan plan(const TrajectoryProblem& problem, const PlanOptions& given) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanOptions options = given;
  // Each attempt may use what is left of the overall budget, so no request outlives its time limit.
  auto budget = [&] {
    SolverOptions s = options.solver;
    s.time_limit_s = std::min(s.time_limit_s, options.time_limit_s - seconds_since(t0));
    return s;
  };
  PlanStats total;
  Plan result;
  auto finish = [&](Plan p) {
    accumulate(total, p.stats);
    p.stats = total;
    p.stats.compute_s = seconds_since(t0);
    p.stats.solver_s = std::max(0.0, p.stats.compute_s - p.stats.constraint_s - p.stats.gradient_s);
    return p;
  };
  if (options.guess == GuessMode::kPaper)
    return finish(solve_refined(problem, budget(), paper_guess(problem, options.seed)));

  // Attempts in a fixed order, each from its own random stream: 0 is the straight line when it is
  // collision-free, else an RRT-Connect path; later ones are new RRT-Connect paths (perturbed lines when the
  // line is clear or no path is found). The first success in attempt order wins unless its duration is far
  // above the limits-based estimate (a poor local optimum that detours): then later attempts run and the
  // shortest success is kept. With threads > 1, attempts run in batches of that size; the choice still walks
  // them in attempt order, so the result does not depend on the thread count (only the work done after a
  // winner does).
  const double T0 = duration_estimate(problem);
  // Every default guess starts at the duration its shape needs (with 3% head room), so SQP begins inside the
  // dynamic limits instead of spending its first iterations finding the time scale.
  auto timed = [&](std::vector<double> z) {
    return time_scaled_guess(problem, std::move(z), kGuessLimitFraction, options.solver.min_duration_s,
                             options.solver.max_duration_s);
  };
  const std::vector<double> line = timed(straight_line_guess(problem, T0));
  auto attempt = [&](int a, const std::atomic<bool>* cancel) {
    std::mt19937_64 rng(attempt_seed(options.seed, a));
    const std::vector<JointVector> path = find_path(problem, rng);
    std::vector<double> z;
    if (path.size() > 2)
      z = timed(path_guess(problem, path));
    else if (a == 0)
      z = line;  // clear (or no path found): the straight line
    else
      z = timed(perturbed_guess(problem, line, 0.2 * a, rng));  // not the same line again
    SolverOptions so = budget();
    so.cancel = cancel;
    return solve_refined(problem, so, z);
  };
  auto good_enough = [&](const Plan& p) { return p.success && p.trajectory.duration <= 2.0 * T0; };
  const int attempts = 1 + std::max(0, options.restarts);
  const int threads = std::clamp(options.threads, 1, attempts);
  bool have = false;
  for (int first = 0; first < attempts && !(have && good_enough(result)); first += threads) {
    if (first > 0 && seconds_since(t0) >= options.time_limit_s) break;
    const int count = std::min(threads, attempts - first);
    std::vector<Plan> batch(count);
    if (count == 1) {
      batch[0] = attempt(first, nullptr);
    } else {
      // An attempt that is good enough makes every later one of its batch irrelevant (the choice walks in
      // attempt order): those are cancelled, which cannot change the result.
      std::vector<std::atomic<bool>> cancel(count);
      for (auto& c : cancel) c = false;
      std::vector<std::thread> workers;
      for (int i = 0; i < count; ++i)
        workers.emplace_back([&, i] {
          batch[i] = attempt(first + i, &cancel[i]);
          if (good_enough(batch[i]))
            for (int j = i + 1; j < count; ++j) cancel[j] = true;
        });
      for (std::thread& w : workers) w.join();
    }
    for (Plan& next : batch) {
      if (have && good_enough(result)) {
        accumulate(total, next.stats);  // work done in parallel after the winner
        continue;
      }
      const bool better =
          next.success && (!result.success || next.trajectory.duration < result.trajectory.duration);
      const bool replace = !have || better || (!result.success && !next.success);
      if (have) accumulate(total, replace ? result.stats : next.stats);  // the stats of the plan let go
      if (replace) result = std::move(next);
      have = true;
    }
  }
  return finish(result);
}

Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous) {
  return replan(problem, options, previous, nullptr);
}

Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const Plan& previous) {
  return replan(problem, options, previous.trajectory, previous.sqp_warm.get());
}

Plan replan(const TrajectoryProblem& problem, const PlanOptions& options, const SplineTrajectory& previous,
            const sqp::SqpWarmStart* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  const bool compatible =
      previous.control.rows() == problem.basis().num_control() && previous.dof() == problem.dof();
  std::vector<double> z =
      compatible ? problem.z_from(previous) : straight_line_guess(problem, duration_estimate(problem));
  if (compatible) {
    // Carry the previous shape over to the new boundary states: blend the start and goal offsets along the
    // spline (Greville abscissae), so the warm start meets the new ends without a kink.
    const BSplineBasis& basis = problem.basis();
    const JointVector d_start = problem.start().q - previous.control.row(0).transpose();
    const JointVector d_goal = problem.goal().q - previous.control.row(basis.num_control() - 1).transpose();
    for (int k = 3; k <= basis.num_control() - 4; ++k) {
      const double g = basis.greville(k);
      for (int j = 0; j < problem.dof(); ++j)
        z[problem.z_index(j, k)] += (1.0 - g) * d_start[j] + g * d_goal[j];
    }
  }
  // The SQP also carries over its quasi-Newton model and active set (same z layout: same K and dof).
  Plan p = options.solver.solver == Solver::kSqp
               ? solve_with_sqp(problem, options.solver, z, compatible ? warm : nullptr)
               : solve_refined(problem, options.solver, z);
  if (p.success) return p;
  Plan fallback = plan(problem, options);
  fallback.stats.n_eval += p.stats.n_eval;
  fallback.stats.attempts += 1;
  fallback.stats.compute_s = seconds_since(t0);
  return fallback;
}

}  // namespace knotspan
