// Structural properties of the strategies' Jacobians: spdup1 is the baseline's finite differences computed
// only where they can be non-zero, spdup3 is spdup2's rows at the worst samples, and the zero blocks of
// eq. 9. Accuracy against an exact reference is test_central_reference.cpp.
#include <gtest/gtest.h>

#include "gradients/gradient_points.hpp"
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {
namespace {

struct Jacobian {
  std::vector<double> values, jac;
  int rows = 0, cols = 0;
  std::unique_ptr<ConstraintFunction> fn;
};

Jacobian compute(Method m, const TrajectoryProblem& p, const std::vector<double>& z) {
  Jacobian out;
  out.fn = make_constraint_function(m, p, p.solver_limits());
  out.rows = out.fn->num_rows();
  out.cols = p.num_z();
  out.values.resize(out.rows);
  out.jac.resize(static_cast<std::size_t>(out.rows) * out.cols);
  out.fn->evaluate(z.data(), out.values.data(), out.jac.data());
  return out;
}

// A realistic point: the straight line plus noise, so that some rows are active and obstacles are near.
std::vector<double> test_point(const TrajectoryProblem& p, int seed) {
  return test::GradientPoint{0, false, test::PointKind::kNearLineFast, static_cast<std::uint64_t>(seed)}.z(p);
}

// The kitchen task; odd tasks get non-zero boundary velocity and acceleration, so that dC/dT matters.
TrajectoryProblem task_problem(int task) {
  return test::gradient_problem(task, task % 2 != 0);
}

class GradientTest : public ::testing::TestWithParam<int> {};

TEST_P(GradientTest, Spdup1EqualsBaselineExactly) {
  const int task = GetParam();
  TrajectoryProblem p = task_problem(task);
  const std::vector<double> z = test_point(p, 100 + task);
  Jacobian base = compute(Method::kBaseline, p, z);
  Jacobian s1 = compute(Method::kSpdup1, p, z);
  ASSERT_EQ(base.rows, 110 * 33);
  ASSERT_EQ(base.cols, 61);
  EXPECT_EQ(base.values, s1.values);
  int nonzero = 0;
  for (std::size_t i = 0; i < base.jac.size(); ++i) {
    // Same differences of the same values; only the order of the arithmetic may differ.
    EXPECT_NEAR(s1.jac[i], base.jac[i], 1e-12) << "row " << i / base.cols << " col " << i % base.cols;
    nonzero += base.jac[i] != 0.0;
  }
  EXPECT_GT(nonzero, 1000);  // the comparison must cover real entries, not only structural zeros
}

TEST_P(GradientTest, Spdup3RowsEqualTheMatchingRowsOfSpdup2) {
  TrajectoryProblem p = test::kitchen_problem(GetParam());
  const std::vector<double> z = test_point(p, 200 + GetParam());
  Jacobian s2 = compute(Method::kSpdup2, p, z);
  Jacobian s3 = compute(Method::kSpdup3, p, z);
  ASSERT_EQ(s3.rows, 11 * 33);
  const int R = p.rows_per_sample();
  for (int row = 0; row < s3.rows; ++row) {
    int sample = 0, r = 0;
    s3.fn->locate(row, sample, r);
    ASSERT_EQ(p.samples()[sample].span, row / R) << "worst sample lies outside its span";
    const int full = sample * R + r;
    EXPECT_EQ(s3.values[row], s2.values[full]);
    // It is the worst sample of its span.
    for (int i = 0; i < p.num_samples(); ++i)
      if (p.samples()[i].span == row / R) {
        EXPECT_LE(s2.values[i * R + r], s3.values[row]);
      }
    for (int c = 0; c < p.num_z(); ++c)
      EXPECT_NEAR(s3.jac[static_cast<std::size_t>(row) * p.num_z() + c],
                  s2.jac[static_cast<std::size_t>(full) * p.num_z() + c], 1e-12)
          << "row " << row << " col " << c;
  }
}

INSTANTIATE_TEST_SUITE_P(KitchenTasks, GradientTest, ::testing::Values(0, 9, 27, 42));

TEST(GradientStructure, Spdup1ComputesOnlyTheNonZeroBlocksOfEq9) {
  // A control point of joint j never moves another joint's kinematic rows, nor samples outside its support.
  TrajectoryProblem p = test::kitchen_problem(5);
  Jacobian base = compute(Method::kBaseline, p, test_point(p, 7));
  const RowLayout& L = p.layout();
  const int R = p.rows_per_sample(), nz = p.num_z(), degree = p.basis().degree();
  auto entry = [&](int sample, int row, int col) {
    return base.jac[static_cast<std::size_t>(sample * R + row) * nz + col];
  };
  for (int i = 0; i < p.num_samples(); ++i)
    for (int j = 0; j < p.dof(); ++j)
      for (int kk : p.mutable_controls()) {
        const int col = p.z_index(j, kk);
        const bool support = kk >= p.samples()[i].first && kk <= p.samples()[i].first + degree;
        for (int jj = 0; jj < p.dof(); ++jj)
          for (int r : {L.q(jj), L.qd(jj), L.qdd(jj)}) {
            if (!support || jj != j) {
              EXPECT_EQ(entry(i, r, col), 0.0);
            }
          }
        if (!support) {
          for (int r = L.tau(0); r < R; ++r) EXPECT_EQ(entry(i, r, col), 0.0);
        }
      }
}

}  // namespace
}  // namespace knotspan
