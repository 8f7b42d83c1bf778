// The dense damped BFGS model (quasi_newton.hpp), both of its branches against what Powell's rule says
// independently of the code: an undamped pair (sᵀy >= 0.2 sᵀBs) gives the secant equation B⁺s = y; a pair
// with too little or negative curvature is replaced by ŷ = θy + (1 − θ)Bs with θ = 0.8 sᵀBs / (sᵀBs − sᵀy),
// so B⁺s = ŷ and sᵀB⁺s = 0.2 sᵀBs, and B⁺ stays symmetric positive definite (what the QP needs).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "planner/sqp/quasi_newton.hpp"

namespace knotspan::sqp {
namespace {

// A fixed symmetric positive definite model to update (not the scaled identity, so Bs is not parallel to s).
Eigen::MatrixXd spd_model() {
  Eigen::MatrixXd A(4, 4);
  A << 4.0, 1.0, 0.5, 0.0,  //
      1.0, 3.0, 0.2, 0.1,   //
      0.5, 0.2, 2.0, 0.3,   //
      0.0, 0.1, 0.3, 1.5;
  return A;
}

QuasiNewton model_at(const Eigen::MatrixXd& B) {
  QuasiNewton qn(static_cast<int>(B.rows()));
  qn.assign(B);  // counts as updated: no first-update rescaling
  return qn;
}

double smallest_eigenvalue(const Eigen::MatrixXd& B) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(B).eigenvalues().minCoeff();
}

TEST(QuasiNewton, AnUndampedPairSatisfiesTheSecantEquation) {
  const Eigen::MatrixXd B = spd_model();
  QuasiNewton qn = model_at(B);
  Eigen::VectorXd s(4), y(4);
  s << 0.3, -0.1, 0.2, 0.05;
  y = 2.0 * s + Eigen::VectorXd::Constant(4, 0.01);  // sᵀy well above 0.2 sᵀBs
  ASSERT_GT(s.dot(y), 0.2 * s.dot(B * s));
  ASSERT_TRUE(qn.update(s, y));
  EXPECT_EQ(qn.damped(), 0);
  const Eigen::MatrixXd& B1 = qn.matrix();
  EXPECT_LE((B1 * s - y).norm(), 1e-12 * y.norm());
  EXPECT_EQ((B1 - B1.transpose()).norm(), 0.0);
  EXPECT_GT(smallest_eigenvalue(B1), 0.0);
}

TEST(QuasiNewton, APairWithNegativeOrTooLittleCurvatureIsDampedToPowellsInterpolation) {
  const Eigen::MatrixXd B = spd_model();
  Eigen::VectorXd s(4);
  s << 0.3, -0.1, 0.2, 0.05;
  const Eigen::VectorXd Bs = B * s;
  const double sBs = s.dot(Bs);
  Eigen::VectorXd little(4);
  little << 0.01, 0.0, 0.0, 0.0;  // sᵀy = 0.003 < 0.2 sᵀBs
  for (const Eigen::VectorXd& y : {Eigen::VectorXd(-s), little, Eigen::VectorXd(0.19 * sBs / s.squaredNorm() * s)}) {
    QuasiNewton qn = model_at(B);
    const double sy = s.dot(y);
    ASSERT_LT(sy, 0.2 * sBs);
    ASSERT_TRUE(qn.update(s, y));
    EXPECT_EQ(qn.damped(), 1);
    const double theta = 0.8 * sBs / (sBs - sy);
    const Eigen::VectorXd y_hat = theta * y + (1.0 - theta) * Bs;
    const Eigen::MatrixXd& B1 = qn.matrix();
    EXPECT_LE((B1 * s - y_hat).norm(), 1e-12 * y_hat.norm()) << "sᵀy = " << sy;
    EXPECT_NEAR(s.dot(B1 * s), 0.2 * sBs, 1e-12 * sBs);
    EXPECT_EQ((B1 - B1.transpose()).norm(), 0.0);
    EXPECT_GT(smallest_eigenvalue(B1), 0.0);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(B1).info(), Eigen::Success);
  }
}

TEST(QuasiNewton, ATinyStepIsSkippedAndLeavesTheModel) {
  const Eigen::MatrixXd B = spd_model();
  QuasiNewton qn = model_at(B);
  const Eigen::VectorXd s = Eigen::VectorXd::Constant(4, 1e-13);
  EXPECT_FALSE(qn.update(s, -s));
  EXPECT_EQ(qn.damped(), 0);
  EXPECT_EQ(qn.matrix(), B);
}

}  // namespace
}  // namespace knotspan::sqp
