#pragma once
// What the SQP solves: min cᵀz s.t. g(z) <= 0, lower <= z <= upper, with a linear objective (knotspan's is T)
// and a dense Jacobian callback. Kept free of project headers so the solver is testable on its own.
#include <Eigen/Core>

namespace knotspan::sqp {

class Nlp {
 public:
  virtual ~Nlp() = default;
  virtual int num_variables() const = 0;
  virtual int num_rows() const = 0;
  virtual const Eigen::VectorXd& cost() const = 0;  // c
  virtual const Eigen::VectorXd& lower() const = 0;
  virtual const Eigen::VectorXd& upper() const = 0;
  // Per-row acceptance tolerance on g (a point with every g_i <= tolerance_i counts as feasible).
  virtual const Eigen::VectorXd& tolerances() const = 0;
  // g(z) and, if J is not null, dg/dz (rows x variables). False when a value or derivative is not finite.
  virtual bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd* J) = 0;
  // Polled once per evaluation: true stops the solve (time limit, cancellation, evaluation budget).
  virtual bool should_stop() { return false; }
};

}  // namespace knotspan::sqp
