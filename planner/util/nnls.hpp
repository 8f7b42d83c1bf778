#pragma once
// Non-negative least squares: min ||A x - b||_2 subject to x >= 0 (Lawson and Hanson, "Solving Least Squares
// Problems", 1974, ch. 23). Small and dense: the KKT certificate fits the multipliers of a plan's active rows
// (at most a few hundred columns of ~160 rows) with it.
#include <Eigen/Core>

#include "planner/util/deadline.hpp"

namespace knotspan {

struct NnlsResult {
  Eigen::VectorXd x;    // >= 0
  double residual = 0;  // ||A x - b||_2
  int iterations = 0;   // outer iterations (columns added)
  bool converged = false;  // the dual test held before the iteration limit
  bool stopped = false;    // the deadline passed first (x is the last feasible iterate, not the optimum)
};

// The passive set's least-squares problems are solved by the normal equations where the passive columns are
// well conditioned and by column-pivoted QR where they are not, so dependent columns are allowed. Stops when no zero variable has a positive dual component above `dual_tol` (relative to
// ||A|| ||b||), or after 3 x columns outer iterations.
NnlsResult nnls(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double dual_tol = 1e-12,
                const Deadline& deadline = {});

}  // namespace knotspan
