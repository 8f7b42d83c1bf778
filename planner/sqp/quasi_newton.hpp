#pragma once
// Quasi-Newton model B ≈ ∇²L of the Lagrangian (the objective is linear, so all curvature comes from the
// constraints through their multipliers).
//
// Design: damped BFGS (Powell 1978) on a dense n x n matrix. n = 61 for knotspan, so a dense update is
// O(n²) ≈ 4k flops, negligible next to one Jacobian; limited-memory or structured (per-span) models would
// save nothing at this size. Powell's damping keeps B positive definite even where sᵀy <= 0 (the Lagrangian
// is not convex: torque and clearance rows curve both ways), which the QP needs (strictly convex). The first
// update rescales the identity by yᵀy/sᵀy (Shanno–Phua) so the model has the problem's units before it has
// any curvature. reset() returns to that scaled identity; the SQP calls it when a line search fails.
#include <Eigen/Core>

namespace knotspan::sqp {

class QuasiNewton {
 public:
  explicit QuasiNewton(int n = 0, double initial_scale = 1.0) { reset(n, initial_scale); }
  void reset(int n, double initial_scale);
  void reset() { reset(static_cast<int>(B_.rows()), scale_); }

  // s = z⁺ − z, y = ∇L(z⁺, λ⁺) − ∇L(z, λ⁺). Returns false when the pair was skipped (s too small).
  bool update(const Eigen::VectorXd& s, const Eigen::VectorXd& y);

  const Eigen::MatrixXd& matrix() const { return B_; }
  // Warm start: a model from an earlier solve of a similar problem (same n).
  void assign(const Eigen::MatrixXd& B) {
    B_ = B;
    updates_ = 1;
  }
  int updates() const { return updates_; }
  int damped() const { return damped_; }

 private:
  Eigen::MatrixXd B_;
  double scale_ = 1.0;
  int updates_ = 0, damped_ = 0;
};

}  // namespace knotspan::sqp
