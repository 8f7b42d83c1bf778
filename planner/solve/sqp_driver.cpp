#include "planner/solve/sqp_driver.hpp"

#include <chrono>
#include <cmath>
#include <optional>

#include "planner/solve/dense_work.hpp"
#include "planner/solve/driver_policy.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/refinement.hpp"
#include "planner/solve/slsqp_rounds.hpp"
#include "planner/solve/sqp_nlp.hpp"
#include "planner/solve/time_optimality.hpp"
#include "planner/sqp/sqp_solver.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

// One SQP solve of `problem`, judged against `judge`'s true limits (the same problem unless re-solving
// against a raised margin).
Plan solve_once(const TrajectoryProblem& problem, const TrajectoryProblem& judge, const SolverOptions& o,
                std::vector<double> z0, const sqp::SqpWarmStart* warm) {
  const auto t0 = std::chrono::steady_clock::now();
  KnotspanNlp nlp(problem, o);
  Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(z0.data(), static_cast<Eigen::Index>(z0.size()));
  for (Eigen::Index i = 0; i < z.size(); ++i)
    if (!std::isfinite(z[i])) z[i] = 0.0;
  sqp::SqpOptions so;
  so.max_evaluations = o.max_evaluations;
  sqp::SqpResult r = sqp::solve_sqp(nlp, z, so, warm);

  Plan plan;
  plan.z.assign(r.z.data(), r.z.data() + r.z.size());
  plan.trajectory = judge.trajectory(plan.z.data());
  plan.check = check_feasibility(judge, plan.trajectory, o.deadline);
  plan.success = plan.check.success;
  plan.success_loose = plan.check.success_loose;
  plan.stats.solver = solver_name(Solver::kSqp);
  plan.stats.solver_status = sqp::sqp_status_name(r.status);
  if (!plan.success) describe_failure(plan);
  if (!plan.check.timed_out) plan.timing = timing_margin(judge, plan.z.data());  // none for an unjudged plan
  plan.sqp_warm = std::make_shared<sqp::SqpWarmStart>(std::move(r.warm));
  plan.notes = judge.notes();
  plan.stats.n_eval = nlp.timers().evaluations;
  plan.stats.constraint_s = nlp.timers().constraint_s;
  plan.stats.gradient_s = nlp.timers().gradient_s;
  plan.stats.qp_s = r.stats.qp_s;
  plan.stats.sqp_iterations = r.stats.iterations;
  plan.stats.qp_iterations = r.stats.qp_iterations;
  plan.stats.attempts = 1;
  // The rows the QPs held on average (the ε-active set), not every sample's rows.
  plan.stats.solver_rows =
      r.stats.iterations > 0 ? static_cast<int>(std::lround(double(r.stats.qp_rows) / r.stats.iterations)) : 0;
  set_wall_time(plan.stats, seconds_since(t0));
  return plan;
}

// Clearance beyond the required one, anywhere on the plan (planning samples and the 10x re-sampling).
double clearance_excess(const TrajectoryProblem& problem, const Plan& p) {
  return p.check.min_clearance_m - problem.options().safety_margin_m;
}

}  // namespace

Plan solve_with_sqp(const TrajectoryProblem& problem, const SolverOptions& given, std::vector<double> z0,
                    const sqp::SqpWarmStart* warm) {
  const SolverOptions o = stage_options(given);
  check_dense_work(problem, o);
  if (must_stop(o)) return stopped_before_solving(problem, o, std::move(z0), Solver::kSqp);
  const DriverPolicy& policy = kDriverPolicy;
  Plan p = solve_once(problem, problem, o, std::move(z0), warm);
  const double floor = policy.sqp_min_clearance_share * problem.options().solver_clearance_margin_m;
  const double excess = clearance_excess(problem, p);
  if (!p.success || !(excess < floor)) return p;
  ProblemOptions tight = problem.options();
  tight.solver_clearance_margin_m +=
      policy.refine_miss_factor * (floor - excess) + policy.refine_clearance_extra_m;
  // The re-solve may in turn miss a limit slightly between samples (the path moved): repaired as
  // refinement.cpp repairs any solve, on top of the raised margin.
  Plan last = p;
  for (int round = 0; round <= policy.refinement_rounds; ++round) {
    if (must_stop(o)) break;
    const TrajectoryProblem tighter(problem.robot(), problem.scene(), problem.start(), problem.goal(), tight);
    Plan q = solve_once(tighter, problem, o, last.z, last.sqp_warm.get());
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
