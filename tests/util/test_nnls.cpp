// Non-negative least squares (planner/util/nnls.hpp) against brute force: on small random problems the
// optimum has a support whose plain least-squares solution is non-negative, so trying every support finds
// the least residual; NNLS must reach it and satisfy its own optimality conditions.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "planner/util/nnls.hpp"

namespace knotspan {
namespace {

double brute_force_residual(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  const int n = static_cast<int>(A.cols());
  double best = b.norm();  // x = 0
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> cols;
    for (int j = 0; j < n; ++j)
      if (mask & (1 << j)) cols.push_back(j);
    Eigen::MatrixXd As(A.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t k = 0; k < cols.size(); ++k) As.col(static_cast<Eigen::Index>(k)) = A.col(cols[k]);
    const Eigen::VectorXd x = As.colPivHouseholderQr().solve(b);
    if ((x.array() >= 0.0).all()) best = std::min(best, (As * x - b).norm());
  }
  return best;
}

TEST(Nnls, ReachesTheBruteForceOptimumOnRandomProblems) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> normal;
  int with_zeros = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 2 + trial % 6, cols = 1 + trial % 7;  // over- and under-determined, dependent columns
    Eigen::MatrixXd A(rows, cols);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
      b[i] = normal(rng);
      for (int j = 0; j < cols; ++j) A(i, j) = normal(rng);
    }
    const NnlsResult r = nnls(A, b);
    ASSERT_TRUE(r.converged) << "trial " << trial;
    EXPECT_TRUE((r.x.array() >= 0.0).all());
    EXPECT_NEAR(r.residual, (A * r.x - b).norm(), 1e-12);
    EXPECT_NEAR(r.residual, brute_force_residual(A, b), 1e-9 * (1.0 + b.norm())) << "trial " << trial;
    // Optimality: no variable can lower the residual (w = A^T (b - A x) <= 0 where x = 0, = 0 where x > 0).
    const Eigen::VectorXd w = A.transpose() * (b - A * r.x);
    for (int j = 0; j < cols; ++j) {
      EXPECT_LE(w[j], 1e-9) << "trial " << trial << ", column " << j;
      if (r.x[j] > 1e-12) {
        EXPECT_NEAR(w[j], 0.0, 1e-9) << "trial " << trial << ", column " << j;
      }
    }
    with_zeros += (r.x.array() == 0.0).any();
  }
  EXPECT_GT(with_zeros, 50);  // the bound constraint was active in many trials, not only interior solutions
}

TEST(Nnls, RecoversNonNegativeCoefficientsExactly) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> positive(0.1, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd A(12, 5);
    for (int i = 0; i < A.rows(); ++i)
      for (int j = 0; j < A.cols(); ++j) A(i, j) = normal(rng);
    Eigen::VectorXd x(5);
    for (int j = 0; j < 5; ++j) x[j] = j % 2 ? 0.0 : positive(rng);
    const NnlsResult r = nnls(A, A * x);
    EXPECT_LT((r.x - x).cwiseAbs().maxCoeff(), 1e-10) << "trial " << trial;
    EXPECT_LT(r.residual, 1e-10);
  }
}

}  // namespace
}  // namespace knotspan
