#pragma once
// What SLSQP sees of a constraint function, and what we remember of its iterates.
//
// SLSQP may be given a subset of the rows (position rows are redundant when the control points are bounded);
// every row is still evaluated and a point counts as acceptable only when *all* rows are within the
// acceptance tolerances.
//
// SLSQP's own ftol/xtol tests either stop after a tiny line-search step far from the optimum or keep
// polishing for dozens of iterations once the worst-sample rows of `spdup3` start switching. Our test:
// converged when the best acceptable T has not dropped by kProgress (relative) over kStallIterations
// gradient calls while the iterates hover within kHover of it.
#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "planner/gradients/constraint_function.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan {

// Acceptance tolerances on the solver rows, which are already tightened (limits x 0.99, clearance + 1.5 mm):
// still well inside the true limits at the samples; the verdict re-checks between samples.
constexpr double kAcceptNormalised = 5e-3;
constexpr double kAcceptClearance_m = 5e-4;

class SqpCallback {
 public:
  // stop_on_convergence = false leaves stopping to NLopt's own tests (the paper's protocol). At `deadline`
  // (as at `cancel`) the next evaluation stops SLSQP, and so does a Jacobian cut short by it.
  SqpCallback(ConstraintFunction& fn, const TrajectoryProblem& problem, bool skip_position_rows,
              const std::atomic<bool>* cancel = nullptr, bool stop_on_convergence = true,
              const Deadline& deadline = {});

  // Evaluates every row at z (sets last_worst()).
  void evaluate_at(const double* z);
  // Evaluates every row at z: is every row within the acceptance tolerances?
  bool acceptable_at(const double* z);
  int num_solver_rows() const { return static_cast<int>(rows_.size()); }
  const std::vector<int>& solver_rows() const { return rows_; }

  // NLopt callbacks (data = this).
  static double objective(unsigned n, const double* x, double* grad, void* data);
  static void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data);

  bool converged() const { return converged_; }
  // Forget the convergence verdict (after the driver moved the iterate), keeping the best points seen.
  void resume() {
    converged_ = false;
    stalled_ = 0;
  }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  // Stopped by the deadline (an evaluation found it passed).
  bool timed_out() const { return timed_out_; }
  const std::string& nonfinite() const { return nonfinite_; }
  // Shortest point that met every row exactly, and shortest acceptable one (empty if none yet).
  const std::vector<double>& best_feasible() const { return best_feasible_; }
  const std::vector<double>& best_acceptable() const { return best_acceptable_; }
  // Where SLSQP last asked for a gradient (its current iterate), empty before the first.
  const std::vector<double>& last_iterate() const { return last_iterate_; }
  // Worst value over all rows of the last evaluation.
  double last_worst() const { return last_worst_; }

 private:
  bool acceptable(const double* values) const;
  bool out_of_time();  // sets timed_out_
  void track(const double* x, unsigned n, bool with_gradient);

  ConstraintFunction& fn_;
  const TrajectoryProblem& problem_;
  const std::atomic<bool>* cancel_;
  Deadline deadline_;
  bool timed_out_ = false;
  int m_full_, t_index_;
  std::vector<int> rows_;
  std::vector<double> values_, jacobian_;
  std::vector<int> row_in_sample_;  // per full row

  std::string nonfinite_;
  std::vector<double> best_feasible_, best_acceptable_, last_iterate_;
  double best_feasible_T_ = std::numeric_limits<double>::infinity();
  double best_acceptable_T_ = std::numeric_limits<double>::infinity();
  double progress_T_ = std::numeric_limits<double>::infinity();
  double last_worst_ = std::numeric_limits<double>::infinity();
  int stalled_ = 0;
  bool converged_ = false;
  bool stop_on_convergence_ = true;
};

}  // namespace knotspan
