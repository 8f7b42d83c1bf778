#pragma once
// Base of the strategies that hand the solver every row at every sample (baseline, spdup1, spdup2):
// N_con = N_pt * rows_per_sample, sample-major.
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {

class PointwiseConstraints : public ConstraintFunction {
 public:
  int num_rows() const override { return problem_.num_samples() * problem_.rows_per_sample(); }
  void locate(int row, int& sample, int& row_in_sample) const override {
    sample = row / problem_.rows_per_sample();
    row_in_sample = row % problem_.rows_per_sample();
  }

 protected:
  using ConstraintFunction::ConstraintFunction;
  // Evaluates z into eval_ and copies all rows to `values`.
  void evaluate_values_only(const double* z, double* values);
};

}  // namespace knotspan
