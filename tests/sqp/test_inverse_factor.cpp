// J = L⁻ᵀ (the QP's starting factor): upper triangular with J Jᵀ = H⁻¹, checked against Eigen's LLT on
// dense and on sparse (partitioned-model-like, with exact zeros) SPD matrices; indefinite H is refused.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "planner/sqp/inverse_factor.hpp"

namespace knotspan::sqp {
namespace {

Eigen::MatrixXd random_spd(int n, double density, std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::bernoulli_distribution keep(density);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i == j || keep(rng)) M(i, j) = N(rng);
  return M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

TEST(InverseCholeskyFactor, IsTheInverseTransposedFactorOfLlt) {
  std::mt19937 rng(9);
  for (int n : {1, 2, 7, 61, 157})
    for (double density : {1.0, 0.05}) {
      const Eigen::MatrixXd H = random_spd(n, density, rng);
      Eigen::MatrixXd J;
      ASSERT_TRUE(inverse_cholesky_factor(H, J)) << n;
      const Eigen::MatrixXd L = H.llt().matrixL();
      const Eigen::MatrixXd want = L.transpose().triangularView<Eigen::Upper>().solve(
          Eigen::MatrixXd::Identity(n, n));
      const double scale = want.cwiseAbs().maxCoeff();
      EXPECT_LT((J - want).cwiseAbs().maxCoeff(), 1e-10 * scale) << "n " << n << " density " << density;
      EXPECT_EQ(J.triangularView<Eigen::StrictlyLower>().toDenseMatrix().cwiseAbs().maxCoeff(), 0.0);
      EXPECT_LT((J * J.transpose() * H - Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-8);
    }
}

TEST(InverseCholeskyFactor, RefusesIndefiniteAndNonFinite) {
  Eigen::MatrixXd H(2, 2);
  H << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and −1
  Eigen::MatrixXd J;
  EXPECT_FALSE(inverse_cholesky_factor(H, J));
  H << 1.0, 0.0, 0.0, std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(inverse_cholesky_factor(H, J));
  H << 1.0, 0.0, 0.0, 0.0;
  EXPECT_FALSE(inverse_cholesky_factor(H, J));
}

}  // namespace
}  // namespace knotspan::sqp
