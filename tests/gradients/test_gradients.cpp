// Every strategy's Jacobian against the baseline's finite differences, entry by entry.
//
// Tolerance: both sides are forward differences with step h = 1e-7 but along different directions (z for the
// baseline, q/qd/qdd for the hybrid rule), so they differ by the truncation error h/2 |d2g| (|d2g| up to ~1e3
// for torque rows at T ~ 1 s, i.e. ~5e-5) plus rounding eps |g| / h (~2e-9). We allow 2e-4 + 1e-3 |J|.
#include <gtest/gtest.h>

#include <random>

#include "planner/gradients/constraint_function.hpp"
#include "planner/solve/initial_guess.hpp"
#include "support/kitchen.hpp"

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
  std::mt19937_64 rng(seed);
  std::vector<double> z = perturbed_guess(p, straight_line_guess(p, duration_estimate(p)), 0.3, rng);
  z[p.t_index()] *= 0.6;  // fast enough that velocity, acceleration and torque rows matter
  return z;
}

BoundaryState moving(const BoundaryState& s, double v, double a) {
  BoundaryState out = s;
  for (int j = 0; j < s.q.size(); ++j) {
    out.qd[j] = v * (j % 2 ? 1 : -1);
    out.qdd[j] = a * (j % 3 ? 1 : -1);
  }
  return out;
}

// The kitchen task; odd tasks get non-zero boundary velocity and acceleration, so that dC/dT matters.
TrajectoryProblem task_problem(int task) {
  const auto& k = test::kitchen();
  BoundaryState start = k.tasks.tasks[task].start, goal = k.tasks.tasks[task].goal;
  if (task % 2) {
    start = moving(start, 0.2, 1.0);
    goal = moving(goal, -0.1, 0.5);
  }
  return TrajectoryProblem(k.robot, k.scene, start, goal, ProblemOptions{});
}

class GradientTest : public ::testing::TestWithParam<int> {};

TEST_P(GradientTest, Spdup1EqualsBaselineExactlyAndSpdup2WithinTheFiniteDifferenceError) {
  const int task = GetParam();
  TrajectoryProblem p = task_problem(task);
  const std::vector<double> z = test_point(p, 100 + task);
  Jacobian base = compute(Method::kBaseline, p, z);
  Jacobian s1 = compute(Method::kSpdup1, p, z);
  Jacobian s2 = compute(Method::kSpdup2, p, z);
  ASSERT_EQ(base.rows, 110 * 33);
  ASSERT_EQ(base.cols, 61);
  EXPECT_EQ(base.values, s1.values);
  EXPECT_EQ(base.values, s2.values);
  int checked = 0, nonzero = 0, bad = 0;
  double worst = 0.0;
  for (int r = 0; r < base.rows; ++r)
    for (int c = 0; c < base.cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * base.cols + c;
      EXPECT_NEAR(s1.jac[i], base.jac[i], 1e-12) << "spdup1 row " << r << " col " << c;
      const double err = std::abs(s2.jac[i] - base.jac[i]);
      const double tol = 2e-4 + 1e-3 * std::abs(base.jac[i]);
      if (err > tol) {
        if (++bad < 10)
          ADD_FAILURE() << "spdup2 row " << p.row_name(r % 33) << " sample " << r / 33 << " col " << c << ": "
                        << s2.jac[i] << " vs baseline " << base.jac[i];
      }
      worst = std::max(worst, err / tol);
      ++checked;
      nonzero += base.jac[i] != 0.0;
    }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(nonzero, 1000);  // the comparison must cover real entries, not only structural zeros
  RecordProperty("worst_error_over_tolerance", std::to_string(worst));
}

TEST_P(GradientTest, Spdup3RowsEqualTheMatchingRowsOfSpdup2) {
  const auto& k = test::kitchen();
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
  const auto& k = test::kitchen();
  TrajectoryProblem p = test::kitchen_problem(5);
  Jacobian base = compute(Method::kBaseline, p, test_point(p, 7));
  const RowLayout& L = p.layout();
  for (int i = 0; i < p.num_samples(); ++i)
    for (int j = 0; j < 6; ++j)
      for (int kk = 3; kk <= 12; ++kk) {
        const int col = p.z_index(j, kk);
        const bool support = kk >= p.samples()[i].first && kk <= p.samples()[i].first + 5;
        for (int jj = 0; jj < 6; ++jj)
          for (int r : {L.q(jj), L.qd(jj), L.qdd(jj)}) {
            const double v = base.jac[static_cast<std::size_t>(i * 33 + r) * 61 + col];
            if (!support || jj != j) {
              EXPECT_EQ(v, 0.0);
            }
          }
        if (!support) {
          for (int r = L.tau(0); r < 33; ++r)
            EXPECT_EQ(base.jac[static_cast<std::size_t>(i * 33 + r) * 61 + col], 0.0);
        }
      }
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

TEST_P(GradientTest, AnalyticRowsEqualBaselineFiniteDifferencesAtTheWorstSamples) {
  const int task = GetParam();
  TrajectoryProblem p = task_problem(task);
  const std::vector<double> z = test_point(p, 300 + task);
  Jacobian base = compute(Method::kBaseline, p, z);
  Jacobian an = compute(Method::kAnalytic, p, z);
  const int R = p.rows_per_sample(), nz = p.num_z();
  int bad = 0, nonzero = 0, skipped = 0;
  for (int row = 0; row < an.rows; ++row) {
    int sample = 0, r = 0;
    an.fn->locate(row, sample, r);
    EXPECT_EQ(an.values[row], base.values[sample * R + r]);
    // Inside an obstacle the depth is a max over the box faces and its minimum along the segment sits where
    // two faces tie: a kink, where the chosen face's normal and a one-sided difference may legitimately
    // disagree.
    if (p.layout().is_collision(r) && an.values[row] > 0.002) {
      ++skipped;
      continue;
    }
    for (int c = 0; c < nz; ++c) {
      const double a = an.jac[static_cast<std::size_t>(row) * nz + c];
      const double b = base.jac[static_cast<std::size_t>(sample * R + r) * nz + c];
      nonzero += b != 0.0;
      if (std::abs(a - b) > 2e-4 + 1e-3 * std::abs(b) && ++bad < 10)
        ADD_FAILURE() << "analytic " << p.row_name(r) << " sample " << sample << " col " << c << ": " << a
                      << " vs baseline " << b;
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(nonzero, 300);
  EXPECT_LT(skipped, an.rows / 10);
}

}  // namespace
}  // namespace knotspan
