#include "planner/solve/sqp_driver.hpp"

#include <chrono>
#include <cmath>

#include "planner/solve/clearance_guard.hpp"
#include "planner/solve/dense_work.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/plan_stats.hpp"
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

}  // namespace

Plan solve_with_sqp(const TrajectoryProblem& problem, const SolverOptions& given, std::vector<double> z0,
                    const sqp::SqpWarmStart* warm) {
  const SolverOptions o = stage_options(given);
  check_dense_work(problem, o);
  if (must_stop(o)) return stopped_before_solving(problem, o, std::move(z0), Solver::kSqp);
  Plan p = solve_once(problem, problem, o, std::move(z0), warm);
  return guard_clearance(problem, o, std::move(p), [&](const TrajectoryProblem& tighter, const Plan& from) {
    return solve_once(tighter, problem, o, from.z, from.sqp_warm.get());
  });
}

}  // namespace knotspan
