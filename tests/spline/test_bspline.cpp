// The clamped uniform B-spline: against an independent Cox-de Boor recursion, partition of unity, clamping,
// derivatives vs finite differences, and exact boundary conditions.
#include <gtest/gtest.h>

#include <random>

#include "planner/spline/trajectory.hpp"

namespace knotspan {
namespace {

// Textbook recursive definition, written independently of the table method under test.
double cox_de_boor(const std::vector<double>& t, int i, int p, double u) {
  if (p == 0) {
    const bool last = u == t.back() && t[i] < t[i + 1] && t[i + 1] == t.back();
    return (t[i] <= u && u < t[i + 1]) || last ? 1.0 : 0.0;
  }
  double a = 0.0, b = 0.0;
  if (t[i + p] > t[i]) a = (u - t[i]) / (t[i + p] - t[i]) * cox_de_boor(t, i, p - 1, u);
  if (t[i + p + 1] > t[i + 1])
    b = (t[i + p + 1] - u) / (t[i + p + 1] - t[i + 1]) * cox_de_boor(t, i + 1, p - 1, u);
  return a + b;
}

TEST(BSplineBasis, KnotsAreClampedAndUniform) {
  BSplineBasis b(5, 16);
  ASSERT_EQ(b.knots().size(), 22u);
  for (int i = 0; i <= 5; ++i) EXPECT_EQ(b.knots()[i], 0.0);
  for (int i = 16; i < 22; ++i) EXPECT_EQ(b.knots()[i], 1.0);
  for (int s = 0; s <= 11; ++s) EXPECT_NEAR(b.knots()[5 + s], s / 11.0, 1e-15);
  EXPECT_EQ(b.num_spans(), 11);
}

TEST(BSplineBasis, ValuesMatchTheRecursiveDefinition) {
  for (auto [p, K] : std::vector<std::pair<int, int>>{{5, 16}, {3, 7}, {4, 12}, {5, 32}}) {
    BSplineBasis b(p, K);
    for (int k = 0; k <= 200; ++k) {
      const double u = k / 200.0;
      double v[10];
      const int first = b.evaluate(u, v, nullptr, nullptr);
      for (int c = 0; c < K; ++c) {
        const double expected = cox_de_boor(b.knots(), c, p, u);
        const double got = (c >= first && c <= first + p) ? v[c - first] : 0.0;
        EXPECT_NEAR(got, expected, 1e-13) << "p=" << p << " K=" << K << " u=" << u << " c=" << c;
      }
    }
  }
}

TEST(BSplineBasis, PartitionOfUnityAndDerivativesSumToZero) {
  BSplineBasis b(5, 16);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    double v0[10], v1[10], v2[10];
    b.evaluate(U(rng), v0, v1, v2);
    double s0 = 0, s1 = 0, s2 = 0;
    for (int r = 0; r <= 5; ++r) {
      EXPECT_GE(v0[r], -1e-15);
      s0 += v0[r];
      s1 += v1[r];
      s2 += v2[r];
    }
    EXPECT_NEAR(s0, 1.0, 1e-14);
    EXPECT_NEAR(s1, 0.0, 1e-11);
    EXPECT_NEAR(s2, 0.0, 1e-9);
  }
}

SplineTrajectory random_trajectory(std::mt19937& rng, double T) {
  SplineTrajectory t;
  t.duration = T;
  // From the test's own generator (Eigen's Random draws from the global rand() state, unseeded here).
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  t.control = Eigen::MatrixXd::NullaryExpr(16, 6, [&]() { return unit(rng); });
  return t;
}

TEST(SplineTrajectory, ClampedEndsEqualEndControlPoints) {
  std::mt19937 rng(2);
  SplineTrajectory t = random_trajectory(rng, 1.7);
  double q0[6], q1[6];
  t.evaluate(0.0, q0, nullptr, nullptr);
  t.evaluate(1.7, q1, nullptr, nullptr);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(q0[j], t.control(0, j), 1e-15);
    EXPECT_NEAR(q1[j], t.control(15, j), 1e-15);
  }
}

TEST(SplineTrajectory, DerivativesEqualCentralDifferences) {
  std::mt19937 rng(3);
  SplineTrajectory tr = random_trajectory(rng, 2.3);
  const double h = 1e-6;
  for (int k = 1; k < 100; ++k) {
    const double t = 2.3 * k / 100.0;
    double q[6], qd[6], qdd[6], qp[6], qm[6], vp[6], vm[6];
    tr.evaluate(t, q, qd, qdd);
    tr.evaluate(t + h, qp, vp, nullptr);
    tr.evaluate(t - h, qm, vm, nullptr);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(qd[j], (qp[j] - qm[j]) / (2 * h), 1e-6 * (1 + std::abs(qd[j])));
      EXPECT_NEAR(qdd[j], (vp[j] - vm[j]) / (2 * h), 1e-4 * (1 + std::abs(qdd[j])));
    }
  }
}

// A caller that tables the basis (the verdict's re-sampling) must get evaluate's state exactly, rounding
// included, from the basis at u_at(t) — also where u_at(u * T) is not u.
TEST(SplineTrajectory, EvaluateFromTheBasisAtUAtIsEvaluateBitForBit) {
  std::mt19937 rng(5);
  int u_moved = 0;  // grid points whose u_at(t) differs from the u that gave t
  for (const double T : {0.37, 1.0, 2.3, 7.9}) {
    SplineTrajectory tr = random_trajectory(rng, T);
    for (int k = 0; k <= 1100; ++k) {
      const double t = static_cast<double>(k) / 1100 * T;
      double q[6], qd[6], qdd[6], q2[6], qd2[6], qdd2[6], b0[10], b1[10], b2[10];
      tr.evaluate(t, q, qd, qdd);
      u_moved += tr.u_at(t) != static_cast<double>(k) / 1100;
      const int first = tr.basis.evaluate(tr.u_at(t), b0, b1, b2);
      tr.evaluate_basis(first, b0, b1, b2, q2, qd2, qdd2);
      for (int j = 0; j < 6; ++j) {
        ASSERT_EQ(q2[j], q[j]) << "t " << t;
        ASSERT_EQ(qd2[j], qd[j]) << "t " << t;
        ASSERT_EQ(qdd2[j], qdd[j]) << "t " << t;
      }
    }
  }
  EXPECT_GT(u_moved, 0);
}

TEST(SplineTrajectory, BoundaryConditionsAreMetExactlyWithNonZeroVelocityAndAcceleration) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  BSplineBasis basis(5, 16);
  for (int trial = 0; trial < 50; ++trial) {
    BoundaryState s, g;
    for (BoundaryState* b : {&s, &g}) {
      b->q = JointVector(6);
      b->qd = JointVector(6);
      b->qdd = JointVector(6);
      for (int j = 0; j < 6; ++j) {
        b->q[j] = 3 * U(rng);
        b->qd[j] = 2 * U(rng);
        b->qdd[j] = 10 * U(rng);
      }
    }
    const double T = 0.5 + 2.0 * (U(rng) + 1.0);
    BoundaryControl bc = boundary_control(basis, s, g, T);
    SplineTrajectory tr;
    tr.duration = T;
    tr.control = Eigen::MatrixXd::Random(16, 6);
    tr.control.topRows(3) = bc.value.topRows(3);
    tr.control.bottomRows(3) = bc.value.bottomRows(3);
    double q[6], qd[6], qdd[6];
    tr.evaluate(0.0, q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(q[j], s.q[j], 1e-12);
      EXPECT_NEAR(qd[j], s.qd[j], 1e-11);
      EXPECT_NEAR(qdd[j], s.qdd[j], 1e-9);
    }
    tr.evaluate(T, q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(q[j], g.q[j], 1e-12);
      EXPECT_NEAR(qd[j], g.qd[j], 1e-11);
      EXPECT_NEAR(qdd[j], g.qdd[j], 1e-9);
    }
    // d(control)/dT by central differences.
    const double h = 1e-6;
    BoundaryControl bp = boundary_control(basis, s, g, T + h), bm = boundary_control(basis, s, g, T - h);
    EXPECT_LT(((bp.value - bm.value) / (2 * h) - bc.d_dT).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(BSplineBasis, RejectsTooFewControlPointsAndLowDegree) {
  EXPECT_THROW(BSplineBasis(5, 5), std::invalid_argument);
  EXPECT_THROW(BSplineBasis(2, 16), std::invalid_argument);
}

}  // namespace
}  // namespace knotspan
