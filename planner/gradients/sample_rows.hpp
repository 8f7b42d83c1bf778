#pragma once
// What the structured SQP (`--solver sqp`) sees of a problem: every row at every sample (the layout of
// spdup2, sample-major: row = sample * rows_per_sample + row_in_sample), but the Jacobian only of the rows
// it asks for.
//
// Why not the per-knot-span rows of spdup3 that SLSQP gets: a span's worst sample is a max over samples,
// whose linearisation jumps when the argmax moves to a neighbour; SLSQP copes with restarts, but an SQP
// zig-zags between the two samples (measured on kitchen task 0: 101 iterations with spdup3's rows, 39 with
// every sample's). The SQP instead passes its QP the ε-active rows (those near their limit at z, plus the
// ones whose multipliers it carries), and those are the only rows differentiated: the strategy decides how.
// - spdup3, analytic: the hybrid chain rule (resp. exact derivatives) at the samples of the requested rows
//   only, for the families those rows need (spdup3's saving: gradients only where they matter);
// - spdup2: the hybrid rule at every sample, as the strategy is defined, then the requested rows;
// - baseline, spdup1: their finite differences on z over every row, then the requested rows.
#include <memory>
#include <vector>

#include "planner/gradients/constraint_function.hpp"
#include "planner/gradients/hybrid_sensitivity.hpp"

namespace knotspan {

class SampleRows {
 public:
  SampleRows(Method method, const TrajectoryProblem& problem, const LimitSet& limits);

  int num_rows() const { return problem_.num_samples() * problem_.rows_per_sample(); }
  // Every row at z (counted as one evaluation, timed as constraint time).
  void values(const double* z, double* g);
  // From the next values() on: far[i * n_external + e] is the distance beyond which external shape e at
  // sample i may read "none within" (its clearance row unmeasured, -1) instead of its exact nearest obstacle
  // (infinity: exact; empty: every distance exact). Ignored by baseline and spdup1 (their own evaluation).
  void set_far(const std::vector<double>& far) { far_.assign(far.begin(), far.end()); }  // no allocation per call
  // dg/dz of `rows` (ascending) at the z of the last values() call, rows.size() x N_z by rows, each row's
  // support only (timed as gradient time).
  void jacobian(const std::vector<int>& rows, sqp::SparseRows& J);
  const ConstraintTimers& timers() const { return full_ ? full_->timers : timers_; }
  // values(), and the finite-difference Jacobians of baseline and spdup1, stop part-way at this deadline
  // (ConstraintFunction::stop_by); the caller sees it passed and uses neither.
  void stop_by(const Deadline& deadline) {
    deadline_ = deadline;
    if (full_) full_->stop_by(deadline);
  }

 private:
  const TrajectoryProblem& problem_;
  const LimitSet& limits_;
  SensitivityFn sensitivity_ = nullptr;  // null: the strategy's own pointwise Jacobian (full_)
  bool every_sample_ = false;            // spdup2: differentiate all samples
  std::unique_ptr<ConstraintFunction> full_;
  std::vector<double> z_, full_jac_, far_;
  Evaluation eval_;
  ConstraintTimers timers_;
  Deadline deadline_;
  std::vector<Families> needed_;
  RowSensitivity sens_;
};

}  // namespace knotspan
