// What the sqp solver differentiates (sample_rows.hpp): every sample's values, and for any requested subset
// of rows exactly those rows of the strategy's full pointwise Jacobian (spdup3 and spdup2: the hybrid rule,
// analytic: the exact derivatives of the per-span strategy at the same samples, baseline: its differences).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "gradients/gradient_points.hpp"
#include "planner/gradients/constraint_function.hpp"
#include "planner/gradients/sample_rows.hpp"

namespace knotspan {
namespace {

struct Full {
  std::vector<double> values, jac;
};

Full full_jacobian(Method m, const TrajectoryProblem& p, const std::vector<double>& z) {
  auto fn = make_constraint_function(m, p, p.solver_limits());
  Full f;
  f.values.resize(fn->num_rows());
  f.jac.resize(static_cast<std::size_t>(fn->num_rows()) * p.num_z());
  fn->evaluate(z.data(), f.values.data(), f.jac.data());
  return f;
}

// A random subset of rows (ascending), about a fifth of them, always with the first and last.
std::vector<int> some_rows(int m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::bernoulli_distribution take(0.2);
  std::vector<int> rows;
  for (int i = 0; i < m; ++i)
    if (i == 0 || i == m - 1 || take(rng)) rows.push_back(i);
  return rows;
}

void expect_rows(const TrajectoryProblem& p, Method m, const Full& reference, double tol, int task) {
  const std::vector<double> z =
      test::GradientPoint{0, false, test::PointKind::kNearLineFast, static_cast<std::uint64_t>(7 + task)}.z(p);
  SampleRows rows(m, p, p.solver_limits());
  ASSERT_EQ(rows.num_rows(), p.num_samples() * p.rows_per_sample());
  std::vector<double> g(rows.num_rows());
  rows.values(z.data(), g.data());
  const Full ref = reference.values.empty() ? full_jacobian(Method::kSpdup2, p, z) : reference;
  EXPECT_EQ(g, ref.values);
  const std::vector<int> asked = some_rows(rows.num_rows(), 11 + task);
  const int nz = p.num_z();
  sqp::SparseRows sparse;
  rows.jacobian(asked, sparse);
  const Eigen::MatrixXd jac = sparse.to_dense();
  int nonzero = 0;
  for (std::size_t k = 0; k < asked.size(); ++k)
    for (int c = 0; c < nz; ++c) {
      const double want = ref.jac[static_cast<std::size_t>(asked[k]) * nz + c];
      ASSERT_NEAR(jac(static_cast<Eigen::Index>(k), c), want, tol * (1.0 + std::abs(want))) << "row " << asked[k] << " col " << c;
      nonzero += want != 0.0;
    }
  EXPECT_GT(nonzero, 500);
}

// The parameter is a kitchen task; kJerk + task is that task on the UR5e with jerk limits (its jerk rows).
constexpr int kJerk = 100;
TrajectoryProblem rows_problem(int param) {
  const int task = param % kJerk;
  return test::gradient_problem(task, task % 2 != 0, false, false, param >= kJerk);
}

class SampleRowsTest : public ::testing::TestWithParam<int> {};

TEST_P(SampleRowsTest, Spdup3RowsAreSpdup2sRowsExactly) {
  const TrajectoryProblem p = rows_problem(GetParam());
  expect_rows(p, Method::kSpdup3, Full{}, 0.0, GetParam());
}

TEST_P(SampleRowsTest, Spdup2AndBaselineRowsAreTheirFullJacobiansRows) {
  const TrajectoryProblem p = rows_problem(GetParam());
  expect_rows(p, Method::kSpdup2, Full{}, 0.0, GetParam());
  const std::vector<double> z = test::GradientPoint{0, false, test::PointKind::kNearLineFast,
                                                    static_cast<std::uint64_t>(7 + GetParam())}
                                    .z(p);
  expect_rows(p, Method::kBaseline, full_jacobian(Method::kBaseline, p, z), 0.0, GetParam());
}

// The per-span strategies' rows are single samples' rows: SampleRows must give exactly those.
void expect_per_span_rows(Method m, int task) {
  const TrajectoryProblem p = rows_problem(task);
  const std::vector<double> z =
      test::GradientPoint{0, false, test::PointKind::kNearLineFast, static_cast<std::uint64_t>(7 + task)}.z(p);
  auto fn = make_constraint_function(m, p, p.solver_limits());
  const int nz = p.num_z(), R = p.rows_per_sample();
  std::vector<double> values(fn->num_rows()), jac(static_cast<std::size_t>(fn->num_rows()) * nz);
  fn->evaluate(z.data(), values.data(), jac.data());
  std::vector<int> asked;
  for (int k = 0; k < fn->num_rows(); ++k) {
    int sample = 0, row = 0;
    fn->locate(k, sample, row);
    asked.push_back(sample * R + row);
  }
  std::vector<int> sorted = asked;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  SampleRows rows(m, p, p.solver_limits());
  std::vector<double> g(rows.num_rows());
  rows.values(z.data(), g.data());
  sqp::SparseRows sparse;
  rows.jacobian(sorted, sparse);
  const Eigen::MatrixXd got = sparse.to_dense();
  for (int k = 0; k < fn->num_rows(); ++k) {
    const std::size_t at = std::lower_bound(sorted.begin(), sorted.end(), asked[k]) - sorted.begin();
    ASSERT_EQ(g[asked[k]], values[k]) << "per-span row " << k;
    for (int c = 0; c < nz; ++c)
      ASSERT_EQ(got(static_cast<Eigen::Index>(at), c), jac[static_cast<std::size_t>(k) * nz + c]) << "per-span row " << k << " col " << c;
  }
}

TEST_P(SampleRowsTest, AnalyticAndSpdup3RowsAreTheirPerSpanRowsExactly) {
  expect_per_span_rows(Method::kAnalytic, GetParam());
  expect_per_span_rows(Method::kSpdup3, GetParam());
}

INSTANTIATE_TEST_SUITE_P(KitchenTasks, SampleRowsTest, ::testing::Values(0, 3, 9, kJerk + 3));

}  // namespace
}  // namespace knotspan
