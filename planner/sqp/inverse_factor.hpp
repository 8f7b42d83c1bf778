#pragma once
// J = L⁻ᵀ for H = L Lᵀ (so J Jᵀ = H⁻¹): the starting point of the dual active-set QP's factorisation.
// Hand-written because Eigen's blocked LLT (tuned for large matrices) and its triangular solve against the
// identity (which does not skip the identity's zeros) took ~10 % of a K = 32 QP's instructions (callgrind);
// this takes n³/6 multiply-adds for each of the two steps.
#include <Eigen/Core>
#include <functional>

namespace knotspan::sqp {

enum class FactorStatus { kDone, kNotPositiveDefinite, kStopped };

// kNotPositiveDefinite if H is not (numerically) positive definite; J is then unspecified. `stop`, if set, is
// asked every 64 columns of each step: both are memory-bound matrix-vector products, ~0.4 s at n = 1500, and
// true ends the factorisation with kStopped (J unspecified).
FactorStatus inverse_cholesky_factor(const Eigen::MatrixXd& H, Eigen::MatrixXd& J,
                                     const std::function<bool()>& stop = {});

}  // namespace knotspan::sqp
