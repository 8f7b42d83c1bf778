#include "bench_qp.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_nlp.hpp"
#include "planner/sqp/qp.hpp"
#include "planner/sqp/sqp_solver.hpp"

namespace knotspan::cli {

namespace {
template <typename F>
double median_us(int calls, F fn) {
  std::vector<double> t;
  for (int b = 0; b < 21; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls; ++i) fn();
    t.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
                calls);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}
}  // namespace

void micro_qp_benchmark(const LoadedWorld& w, const TaskSet& tasks, const ProblemOptions& po) {
  const Task& t = tasks.tasks[0];
  TrajectoryProblem p(w.world, t.start, t.goal, po);
  // The linearisation where the sqp plan of task 0 ends, with the model and active set it reached: the QP of
  // a late iteration (the typical one: most iterations are near the optimum).
  PlanOptions po_sqp;
  po_sqp.solver.solver = Solver::kSqp;
  const Plan planned = plan(p, po_sqp);
  KnotspanNlp nlp(p, po_sqp.solver);
  const Eigen::VectorXd z =
      Eigen::Map<const Eigen::VectorXd>(planned.z.data(), static_cast<Eigen::Index>(planned.z.size()));
  const sqp::SqpWarmStart& warm_start = *planned.sqp_warm;
  Eigen::VectorXd g;
  nlp.values(z, g);
  // The QP as the SQP builds it: the ε-active rows (sqp_solver.hpp, SqpOptions::activity) and the rows of
  // the warm active set, which is in the Nlp's numbering (rows, then m + j / m + n + j for the bounds).
  const int m = nlp.num_rows(), n = nlp.num_variables();
  const double activity = sqp::SqpOptions{}.activity;
  std::vector<char> take(static_cast<std::size_t>(m), 0);
  for (int i = 0; i < m; ++i) take[i] = g[i] >= -activity * nlp.tolerances()[i];
  for (int k : warm_start.active)
    if (k >= 0 && k < m) take[k] = 1;
  std::vector<int> rows, position(static_cast<std::size_t>(m), -1);
  for (int i = 0; i < m; ++i)
    if (take[i]) {
      position[i] = static_cast<int>(rows.size());
      rows.push_back(i);
    }
  const int mq = static_cast<int>(rows.size());
  std::vector<int> warm_active;
  for (int k : warm_start.active) {
    if (k >= 0 && k < m)
      warm_active.push_back(position[k]);
    else if (k >= m && k < m + 2 * n)
      warm_active.push_back(k - m + mq);
  }
  // The rows come sparse from the Nlp, as in the SQP (the QP's time does not include differentiating them).
  sqp::SparseRows A;
  nlp.jacobian(rows, A);
  Eigen::VectorXd b(mq);
  for (int k = 0; k < mq; ++k) b[k] = -g[rows[k]];
  const Eigen::VectorXd lower = nlp.lower() - z, upper = nlp.upper() - z;
  const sqp::QpView qp{warm_start.hessian, nlp.cost(), A, b, lower, upper};
  sqp::QpResult cold_r, warm_r;
  const double cold = median_us(20, [&] { cold_r = sqp::solve_qp(qp); });
  const double warm = median_us(20, [&] { warm_r = sqp::solve_qp(qp, {}, &warm_active); });
  std::printf(
      "  one QP at K = %d (%d ε-active of %d rows x %d variables, %zu active; end of the sqp plan of task 0, "
      "%s, %s):\n",
      p.basis().num_control(), mq, m, n, cold_r.active.size(),
      planned.stats.solver_status.c_str(), sqp::qp_status_name(cold_r.status));
  long nonzeros = 0, placeholders = 0;
  for (int k = 0; k < mq; ++k) {
    nonzeros += A.nonzeros(k);
    placeholders += A.nonzeros(k) == 0;
  }
  std::printf("    rows: %.1f non-zeros of %d columns on average, %ld all-zero placeholders\n",
              mq ? static_cast<double>(nonzeros) / mq : 0.0, nlp.num_variables(), placeholders);
  std::printf(
      "    sqp (Goldfarb-Idnani)  cold %8.1f us (%d active-set changes), warm from the last active set "
      "%8.1f us (%d)\n",
      cold, cold_r.iterations, warm, warm_r.iterations);
  // SLSQP's LSQ subproblem runs inside nlopt_optimize and cannot be timed alone: its time outside the
  // constraint function per evaluation, planning the same task, is an upper bound (it includes the driver).
  const Plan s = plan(p, PlanOptions{});
  const double outside = std::max(0.0, s.stats.compute_s - s.stats.constraint_s - s.stats.gradient_s);
  std::printf(
      "    slsqp (NLopt)          not separable; its plan's time outside the constraint function per "
      "evaluation (upper bound: includes guesses, verdicts, driver) %8.1f us over %ld evaluations\n",
      1e6 * outside / std::max(1L, s.stats.n_eval), s.stats.n_eval);
  std::printf(
      "    sqp plan of the same task: QP %.1f us per iteration (%d iterations, %d active-set changes)\n",
      1e6 * planned.stats.qp_s / std::max(1, planned.stats.sqp_iterations), planned.stats.sqp_iterations,
      planned.stats.qp_iterations);
}

}  // namespace knotspan::cli
