#pragma once
// Base of the per-knot-span strategies (spdup3, analytic): every row is evaluated at every sample, but the
// solver sees, for each knot span and row, only the worst sample (N_con = spans * rows_per_sample), and
// gradients are computed only at those samples and only for the families that selected them. The strategies
// differ only in how a sample's rows are differentiated (the hybrid chain rule or exact derivatives).
#include <vector>

#include "planner/gradients/constraint_function.hpp"
#include "planner/gradients/hybrid_sensitivity.hpp"

namespace knotspan {

class PerSpan final : public ConstraintFunction {
 public:
  PerSpan(const TrajectoryProblem& p, const LimitSet& l, SensitivityFn sensitivity);

  static int rows_for(const TrajectoryProblem& p) { return p.num_spans() * p.rows_per_sample(); }
  int num_rows() const override { return rows_for(problem_); }
  void locate(int row, int& sample, int& row_in_sample) const override {
    sample = worst_[row];
    row_in_sample = row % problem_.rows_per_sample();
  }

 private:
  void write_values(double* values) override;
  void write_jacobian(const double* z, double* jacobian) override;

  std::vector<int> worst_;  // per solver row: the sample it stands for
  std::vector<Families> needed_;
  std::vector<char> selected_;
  RowSensitivity sens_;
  SensitivityFn sensitivity_;
};

}  // namespace knotspan
