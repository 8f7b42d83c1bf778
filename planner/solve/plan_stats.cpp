#include "planner/solve/plan_stats.hpp"

#include <algorithm>

namespace knotspan {

namespace {

// What every combination adds: the evaluations and the time spent in them and in the QPs.
void add_evaluation_work(PlanStats& total, const PlanStats& other) {
  total.n_eval += other.n_eval;
  total.constraint_s += other.constraint_s;
  total.gradient_s += other.gradient_s;
  total.qp_s += other.qp_s;
}

}  // namespace

void add_solve(PlanStats& total, const PlanStats& other) {
  add_evaluation_work(total, other);
  total.sqp_iterations += other.sqp_iterations;
  total.qp_iterations += other.qp_iterations;
  total.attempts += other.attempts;
  total.solver = other.solver;
  total.solver_status = other.solver_status;
  total.solver_rows = std::max(total.solver_rows, other.solver_rows);
}

void add_wall_time(PlanStats& total, const PlanStats& other) {
  total.compute_s += other.compute_s;
  total.solver_s += other.solver_s;
}

void add_earlier_work(PlanStats& later, const PlanStats& earlier) {
  add_evaluation_work(later, earlier);
  add_wall_time(later, earlier);
}

void add_earlier_level(PlanStats& later, const PlanStats& earlier) {
  add_earlier_work(later, earlier);
  later.sqp_iterations += earlier.sqp_iterations;
  later.qp_iterations += earlier.qp_iterations;
}

void add_failed_warm_start(PlanStats& fallback, const PlanStats& warm, double compute_s) {
  fallback.n_eval += warm.n_eval;
  fallback.attempts += 1;
  fallback.compute_s = compute_s;
}

void set_wall_time(PlanStats& stats, double compute_s) {
  stats.compute_s = compute_s;
  stats.solver_s = std::max(0.0, stats.compute_s - stats.constraint_s - stats.gradient_s);
}

}  // namespace knotspan
