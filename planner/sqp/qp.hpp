#pragma once
// Dense strictly convex QP:  min ½ dᵀHd + cᵀd  s.t.  A d ≤ b,  l ≤ d ≤ u   (H symmetric positive definite).
//
// Design: Goldfarb–Idnani dual active-set method (Math. Programming 27, 1983). Why this one for knotspan's
// SQP subproblems (61 variables, ~300 rows, 120 finite bounds, typically 20–60 active):
// - it starts from the unconstrained minimum −H⁻¹c and adds one violated row at a time, so its cost grows
//   with the number of *active* rows, not with all rows (a primal method would first need a feasible point,
//   i.e. a phase 1 as expensive as the QP itself);
// - every iterate is dual feasible, so a row that can never be satisfied together with the active ones is
//   detected exactly (status kInfeasible), which is what the SQP's elastic mode needs;
// - the only factorisation is of H (Cholesky, once per QP) plus Givens updates of a QR of L⁻¹N_A, so adding
// or
//   dropping a row costs O(n²);
// - it warm-starts from a guessed active set (the previous SQP iteration's): those rows are made active as
//   equalities first, rows whose multipliers come out negative are dropped, and the dual loop continues
//   from there (a dual-feasible start), which usually leaves only a handful of additions.
// Simple bounds are rows too, but with unit normals their products cost one column read of J (no matrix).
// No code from other QP libraries was used; this follows the paper's algorithm.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "planner/sqp/sparse_rows.hpp"

namespace knotspan::sqp {

// The QP as the solver reads it, by reference, its rows sparse (the SQP's rows come so from the Nlp).
struct QpView {
  const Eigen::MatrixXd& H;              // n x n, SPD
  const Eigen::VectorXd& c;              // n
  const SparseRows& A;                   // m x n (m may be 0)
  const Eigen::VectorXd& b;              // m
  const Eigen::VectorXd &lower, &upper;  // n; ±infinity for no bound
};

// The same with its own dense rows (tests, small problems): solve_qp converts the rows once per call.
struct QpProblem {
  Eigen::MatrixXd H;
  Eigen::VectorXd c;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  Eigen::VectorXd lower, upper;
};

enum class QpStatus { kOptimal, kInfeasible, kIterationLimit, kNotConvex, kStopped };
const char* qp_status_name(QpStatus s);

// Constraint indices used for active sets: 0..m-1 rows, m+j lower bound of d_j, m+n+j upper bound of d_j.
struct QpResult {
  QpStatus status = QpStatus::kIterationLimit;
  Eigen::VectorXd d;
  Eigen::VectorXd lambda;    // m, >= 0, multipliers of the rows
  Eigen::VectorXd mu_lower;  // n, >= 0
  Eigen::VectorXd mu_upper;  // n, >= 0
  std::vector<int> active;   // in the order they were added
  double objective = 0.0;
  int iterations = 0;  // additions plus drops (the work done)
  // kInfeasible: index of the constraint that could not be satisfied together with `active`.
  int blocking = -1;
};

struct QpOptions {
  double feasibility_tol = 1e-10;  // on violation / |normal| (rows are normalised, bounds have unit normals)
  int max_iterations = 0;          // 0: 10 (m + 2n)
  // Asked before the factorisation and every few active-set changes (each O(n^2)): true ends the QP with
  // kStopped (the SQP's time limit or cancellation; at n ~ 2000 a QP can otherwise run for seconds).
  std::function<bool()> stop;
};

// warm: active set guess (indices as above; unknown or out-of-range entries are ignored).
QpResult solve_qp(const QpView& qp, const QpOptions& options = {}, const std::vector<int>* warm = nullptr);
QpResult solve_qp(const QpProblem& qp, const QpOptions& options = {}, const std::vector<int>* warm = nullptr);

// Largest violation of stationarity, primal feasibility, dual feasibility and complementarity of (d, λ, μ)
// (an independent certificate used by tests and the SQP's own checks).
struct KktResiduals {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;
};
KktResiduals kkt_residuals(const QpView& qp, const QpResult& r);
KktResiduals kkt_residuals(const QpProblem& qp, const QpResult& r);

}  // namespace knotspan::sqp
