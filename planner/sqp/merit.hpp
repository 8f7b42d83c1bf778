#pragma once
// ℓ1 exact-penalty merit φ(z) = cᵀz + ν Σ_i w_i max(0, g_i(z)) and its backtracking (Armijo) line search.
//
// Design: the ℓ1 penalty is exact for ν w_i > λ_i, needs no second-order information, and its directional
// derivative along a QP step is available in closed form (cᵀd − ν‖g⁺‖_w when the step satisfies the
// linearisation), so Armijo backtracking is cheap: one constraint evaluation (values only) per trial. A
// filter would accept more steps but needs more bookkeeping; the clearance rows are not smooth (nearest
// obstacle switches) anyway, which hurts both equally. The penalty follows Powell's rule: 1.5 × the largest
// multiplier (per unit weight), decaying half-way towards it when it was larger (the line search is
// non-monotone anyway, see sqp_solver.cpp).
//
// Weights: a violation counts in units of its row's acceptance tolerance, as in the KKT test's primal
// measure (w_i = max_k tol_k / tol_i, so the rows with the loosest tolerance weigh 1). In knotspan that makes
// 1 mm of penetration weigh as much as a 1 % overshoot of a normalised row; unweighted it weighed as a 0.1 %
// overshoot, so the line search took steps that went centimetres into an obstacle for a shorter T, and the
// iterations after them crept back out (kitchen, default mode: 16 % fewer evaluations with the weights, the
// same median T).
#include <Eigen/Core>
#include <vector>

namespace knotspan::sqp {

struct Merit {
  double penalty = 0.0;
  Eigen::VectorXd weight;  // per row; empty: every row weighs 1

  // w_i = max_k tol_k / tol_i from the rows' acceptance tolerances.
  void set_weights(const Eigen::VectorXd& tolerances);
  double weight_of(int row) const { return weight.size() ? weight[row] : 1.0; }
  // Σ_i w_i max(0, g_i) over every row ...
  double violation(const Eigen::VectorXd& g) const;
  // ... or over `rows` only, g holding their values in that order.
  double violation(const Eigen::VectorXd& g, const std::vector<int>& rows) const;
  double value(double objective, const Eigen::VectorXd& g) const {
    return objective + penalty * violation(g);
  }
  // Raise the penalty so the QP step is a descent direction of φ (ν w_i > λ_i); lambda: multipliers of
  // `rows`.
  void update(const Eigen::VectorXd& lambda, const std::vector<int>& rows);
  // Directional derivative of φ along a step that satisfies the linearisation to the share `reached` of the
  // violation (1 for an ordinary QP step, 1 − ξ in elastic mode); `violation` = violation(g) at the point.
  double derivative(double c_dot_d, double violation, double reached) const {
    return c_dot_d - penalty * reached * violation;
  }
};

// Armijo's sufficient decrease for a trial step α.
constexpr double kArmijo = 1e-4;
inline bool sufficient_decrease(double phi0, double dphi0, double alpha, double phi) {
  return phi <= phi0 + kArmijo * alpha * dphi0;
}
// Next trial step: minimiser of the quadratic through φ(0), φ'(0), φ(α), kept inside [0.1α, 0.5α].
double backtrack(double phi0, double dphi0, double alpha, double phi);

}  // namespace knotspan::sqp
