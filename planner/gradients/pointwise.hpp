#pragma once
// Base of the strategies that hand the solver every row at every sample (baseline, spdup1, spdup2):
// N_con = N_pt * rows_per_sample, sample-major.
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {

class PointwiseConstraints : public ConstraintFunction {
 public:
  static int rows_for(const TrajectoryProblem& p) { return p.num_samples() * p.rows_per_sample(); }
  int num_rows() const override { return rows_for(problem_); }
  void locate(int row, int& sample, int& row_in_sample) const override {
    sample = row / problem_.rows_per_sample();
    row_in_sample = row % problem_.rows_per_sample();
  }

 protected:
  using ConstraintFunction::ConstraintFunction;
  // Copies all rows of eval_ to `values`.
  void write_values(double* values) override;
};

}  // namespace knotspan
