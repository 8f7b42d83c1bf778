// The spline's third derivative (jerk rows, verifier): the basis's third u-derivative against central
// differences of its second, asking for it leaves the first two bit for bit unchanged, and the trajectory's
// jerk is the time derivative of its acceleration (linear in the control points times T^-3).
#include <gtest/gtest.h>

#include <random>

#include "planner/spline/trajectory.hpp"

namespace knotspan {
namespace {

TEST(SplineJerk, ThirdBasisDerivativeIsTheDerivativeOfTheSecond) {
  for (auto [p, K] : std::vector<std::pair<int, int>>{{5, 16}, {3, 7}, {4, 12}, {7, 20}}) {
    BSplineBasis b(p, K);
    const double h = 1e-6;
    double worst = 0.0, scale = 0.0;
    for (int k = 0; k <= 400; ++k) {
      // Inside a span (the third derivative of a cubic jumps at the knots), and away from [0, 1]'s ends.
      const double u = (k + 0.37) / 401.0;
      if (b.span(u - h) != b.span(u + h)) continue;
      double v0[10], v1[10], v2[10], v3[10], w0[10], w2m[10], w2p[10];
      const int first = b.evaluate(u, v0, v1, v2, v3);
      ASSERT_EQ(b.evaluate(u - h, w0, nullptr, w2m), first);
      ASSERT_EQ(b.evaluate(u + h, w0, nullptr, w2p), first);
      for (int r = 0; r <= p; ++r) {
        worst = std::max(worst, std::abs(v3[r] - (w2p[r] - w2m[r]) / (2.0 * h)));
        scale = std::max(scale, std::abs(v3[r]));
      }
    }
    EXPECT_GT(scale, 1.0);
    // Central differences: h^2 |B''''''| / 6 truncation and 1e-16 |B''| / h rounding, far below 1e-5 x scale.
    EXPECT_LT(worst, 1e-5 * scale) << "p=" << p << " K=" << K;
  }
}

TEST(SplineJerk, AskingForTheThirdDerivativeChangesNothingElse) {
  BSplineBasis b(5, 16);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double u = U(rng);
    double a0[10], a1[10], a2[10], c0[10], c1[10], c2[10], c3[10];
    const int fa = b.evaluate(u, a0, a1, a2);
    const int fc = b.evaluate(u, c0, c1, c2, c3);
    ASSERT_EQ(fa, fc);
    for (int r = 0; r <= 5; ++r) {
      EXPECT_EQ(a0[r], c0[r]);
      EXPECT_EQ(a1[r], c1[r]);
      EXPECT_EQ(a2[r], c2[r]);
    }
    double s3 = 0.0;
    for (int r = 0; r <= 5; ++r) s3 += c3[r];
    EXPECT_NEAR(s3, 0.0, 1e-7);  // the derivatives of a partition of unity sum to zero
  }
}

TEST(SplineJerk, JerkIsTheTimeDerivativeOfTheAccelerationTimesTheCubeOfOneOverT) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const double T : {0.4, 1.7, 6.0}) {
    SplineTrajectory t;
    t.duration = T;
    t.control = Eigen::MatrixXd::NullaryExpr(16, 6, [&]() { return unit(rng); });
    const double h = 1e-5 * T;
    double worst = 0.0, scale = 0.0;
    for (int k = 1; k < 200; ++k) {
      const double time = T * k / 200.0;
      double jerk[6], am[6], ap[6];
      t.evaluate_jerk(time, jerk);
      t.evaluate(time - h, nullptr, nullptr, am);
      t.evaluate(time + h, nullptr, nullptr, ap);
      for (int j = 0; j < 6; ++j) {
        worst = std::max(worst, std::abs(jerk[j] - (ap[j] - am[j]) / (2.0 * h)));
        scale = std::max(scale, std::abs(jerk[j]));
      }
    }
    EXPECT_GT(scale, 1.0 / (T * T * T));
    EXPECT_LT(worst, 1e-5 * scale) << "T=" << T;
    // Scaling T by 2 scales the jerk of the same control points by 1/8.
    SplineTrajectory slow = t;
    slow.duration = 2.0 * T;
    double fast_jerk[6], slow_jerk[6];
    t.evaluate_jerk(0.3 * T, fast_jerk);
    slow.evaluate_jerk(0.6 * T, slow_jerk);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(slow_jerk[j], fast_jerk[j] / 8.0, 1e-12 * std::abs(fast_jerk[j]) + 1e-15);
  }
}

}  // namespace
}  // namespace knotspan
