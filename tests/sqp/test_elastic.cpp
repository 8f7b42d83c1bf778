// Elastic mode (elastic.hpp) on QPs whose answer is known by hand.
#include <gtest/gtest.h>

#include <vector>

#include "planner/sqp/elastic.hpp"

namespace knotspan::sqp {
namespace {

// Three violated rows (g = 1 each) of a 2-variable step: d0 <= -1 and d0 >= 1 contradict each other, d1 <= -1
// could be met alone. H = I, c = 0, |d| <= 2.
struct ConflictQp {
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(2), g = Eigen::VectorXd::Ones(3), b = -g;
  Eigen::VectorXd lower = Eigen::VectorXd::Constant(2, -2.0), upper = Eigen::VectorXd::Constant(2, 2.0);
  SparseRows A;
  ConflictQp() {
    Eigen::MatrixXd a(3, 2);
    a << 1, 0, -1, 0, 0, 1;
    A = SparseRows(a);
  }
  QpView view() const { return {H, c, A, b, lower, upper}; }
};

TEST(Elastic, OneSlackIsPinnedByTwoRowsThatDisagreeAndRepairsNothing) {
  const ConflictQp q;
  const ElasticResult e = solve_elastic(q.view(), q.g, 1e4);
  ASSERT_EQ(e.qp.status, QpStatus::kOptimal);
  EXPECT_NEAR(e.xi, 1.0, 1e-9);
  EXPECT_NEAR(e.qp.d[1], 0.0, 1e-9);  // the row that could be met alone is not
}

TEST(Elastic, ASlackPerRowRepairsTheRowThatCanBeRepaired) {
  const ConflictQp q;
  const ElasticResult e =
      solve_elastic(q.view(), q.g, 1e4, Eigen::VectorXd::Ones(3), std::vector<int>{1, 2, 3}, 4);
  ASSERT_EQ(e.qp.status, QpStatus::kOptimal);
  EXPECT_NEAR(e.qp.d[1], -1.0, 1e-3);  // its ξ costs 1e4 / 3 per unit, the step ½
  EXPECT_NEAR(e.qp.d[0], 0.0, 1e-9);   // neither contradicting row may get worse
  EXPECT_NEAR(e.xi, 2.0 / 3.0, 1e-3);  // the share of the violation the step leaves
  // The linearisation holds with each row's own ξ: g + a d <= ξ g (rows 0 and 1 stay at 1, row 2 at ~0).
  const Eigen::VectorXd lin = q.g + q.A.times(e.qp.d);
  EXPECT_LE(lin[0], 1.0 + 1e-9);
  EXPECT_LE(lin[1], 1.0 + 1e-9);
  EXPECT_LE(lin[2], 1e-3);
  // The active set is in the 2-variable numbering (rows 0..2, bounds 3..6), without the slacks' bounds.
  for (int k : e.qp.active) EXPECT_LT(k, 3 + 2 * 2);
}

TEST(Elastic, RowsThatShareASlackAreRepairedTogetherOrNotAtAll) {
  const ConflictQp q;
  const Eigen::VectorXd w = Eigen::VectorXd::Ones(3);
  // The two contradicting rows share group 0 and the third has its own: the third is repaired.
  const ElasticResult apart = solve_elastic(q.view(), q.g, 1e4, w, std::vector<int>{0, 0, 1}, 2);
  ASSERT_EQ(apart.qp.status, QpStatus::kOptimal);
  EXPECT_NEAR(apart.qp.d[1], -1.0, 1e-3);
  // The third shares with one of the contradicting rows: that row cannot shrink, so neither can the third.
  const ElasticResult shared = solve_elastic(q.view(), q.g, 1e4, w, std::vector<int>{1, 0, 0}, 2);
  ASSERT_EQ(shared.qp.status, QpStatus::kOptimal);
  EXPECT_NEAR(shared.qp.d[1], 0.0, 1e-9);
  EXPECT_NEAR(shared.xi, 1.0, 1e-9);
}

}  // namespace
}  // namespace knotspan::sqp
