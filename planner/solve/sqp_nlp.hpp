#pragma once
// A knotspan ConstraintFunction seen as an sqp::Nlp: min T over z, the solver rows (position rows left to the
// control-point bounds, as for SLSQP), per-row acceptance tolerances of sqp_callback.hpp, and a stop test for
// the time limit, the evaluation budget and cancellation.
#include <atomic>
#include <chrono>

#include "planner/gradients/constraint_function.hpp"
#include "planner/solve/plan.hpp"
#include "planner/sqp/nlp.hpp"

namespace knotspan {

class KnotspanNlp : public sqp::Nlp {
 public:
  KnotspanNlp(ConstraintFunction& fn, const TrajectoryProblem& problem, const SolverOptions& options);

  int num_variables() const override { return static_cast<int>(cost_.size()); }
  int num_rows() const override { return static_cast<int>(rows_.size()); }
  const Eigen::VectorXd& cost() const override { return cost_; }
  const Eigen::VectorXd& lower() const override { return lower_; }
  const Eigen::VectorXd& upper() const override { return upper_; }
  const Eigen::VectorXd& tolerances() const override { return tolerances_; }
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd* J) override;
  bool should_stop() override;

 private:
  ConstraintFunction& fn_;
  const SolverOptions& options_;
  std::chrono::steady_clock::time_point t0_;
  std::vector<int> rows_;  // solver rows among fn's rows
  Eigen::VectorXd cost_, lower_, upper_, tolerances_;
  std::vector<double> values_, jacobian_;
};

}  // namespace knotspan
