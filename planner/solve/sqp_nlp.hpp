#pragma once
// A knotspan problem seen as an sqp::Nlp: min T over z, every sample's rows (sample_rows.hpp) but the
// position rows (left to the control-point bounds, as for SLSQP), per-row acceptance tolerances of
// sqp_callback.hpp, the same control-point bounds as SLSQP, and a stop test for the deadline (the options'
// own, or time_limit_s from construction, whichever comes first) and cancellation.
#include <atomic>

#include "planner/gradients/sample_rows.hpp"
#include "planner/solve/plan.hpp"
#include "planner/sqp/nlp.hpp"

namespace knotspan {

class KnotspanNlp : public sqp::Nlp {
 public:
  KnotspanNlp(const TrajectoryProblem& problem, const SolverOptions& options);

  int num_variables() const override { return static_cast<int>(cost_.size()); }
  int num_rows() const override { return static_cast<int>(rows_.size()); }
  const Eigen::VectorXd& cost() const override { return cost_; }
  const Eigen::VectorXd& lower() const override { return lower_; }
  const Eigen::VectorXd& upper() const override { return upper_; }
  const Eigen::VectorXd& tolerances() const override { return tolerances_; }
  void values(const Eigen::VectorXd& z, Eigen::VectorXd& g) override;
  void jacobian(const std::vector<int>& rows, sqp::SparseRows& J) override;
  // Links certainly farther than activity · kAcceptClearance_m (+ 1 µm) beyond their required clearance
  // from every obstacle are not measured (their rows read -1), except at the rows in `exact`.
  void relax_far_rows(double activity, const std::vector<int>& exact) override;
  bool should_stop() override;
  // Elements: the knot spans (a row's sample lies in one span, whose p + 1 control points per joint and T
  // are all it depends on).
  int num_elements() const override { return problem_.num_spans(); }
  int element_of_row(int row) const override;
  std::vector<int> element_variables(int span) const override;
  const ConstraintTimers& timers() const { return fn_.timers(); }
  // The (sample, row in sample) an Nlp row stands for.
  void locate(int row, int& sample, int& row_in_sample) const;

 private:
  const TrajectoryProblem& problem_;
  SampleRows fn_;
  const SolverOptions& options_;
  Deadline deadline_;
  std::vector<int> rows_;  // Nlp row -> row of fn_
  Eigen::VectorXd cost_, lower_, upper_, tolerances_;
  std::vector<double> values_, far_;
  std::vector<int> asked_;
};

}  // namespace knotspan
