// The ℓ1 merit: violations weighted in units of each row's acceptance tolerance, Powell's penalty rule per
// unit weight (so the weighted penalty stays exact: ν w_i > λ_i), and the backtracking step kept in range.
#include <gtest/gtest.h>

#include <vector>

#include "planner/sqp/merit.hpp"

namespace knotspan::sqp {
namespace {

TEST(Merit, ViolationCountsInUnitsOfEachRowsTolerance) {
  Merit m;
  Eigen::VectorXd tol(3);
  tol << 5e-3, 5e-4, 5e-3;  // a normalised row, a clearance row (metres), a normalised row
  m.set_weights(tol);
  EXPECT_DOUBLE_EQ(m.weight[0], 1.0);
  EXPECT_DOUBLE_EQ(m.weight[1], 10.0);
  Eigen::VectorXd g(3);
  g << 0.01, 0.002, -0.5;  // 1 % over, 2 mm in, well inside
  EXPECT_DOUBLE_EQ(m.violation(g), 0.01 + 10.0 * 0.002);
  // The same rows given as a subset, in another order, count the same.
  Eigen::VectorXd sub(2);
  sub << 0.002, 0.01;
  EXPECT_DOUBLE_EQ(m.violation(sub, {1, 0}), 0.01 + 10.0 * 0.002);
  m.penalty = 2.0;
  EXPECT_DOUBLE_EQ(m.value(1.5, g), 1.5 + 2.0 * (0.01 + 0.02));
  EXPECT_DOUBLE_EQ(m.derivative(-0.1, m.violation(g), 0.5), -0.1 - 2.0 * 0.5 * 0.03);
}

TEST(Merit, WithoutWeightsEveryRowWeighsOne) {
  Merit m;
  Eigen::VectorXd g(3);
  g << 0.01, 0.002, -0.5;
  EXPECT_DOUBLE_EQ(m.violation(g), 0.012);
  Eigen::VectorXd tol(2);
  tol << 1e-3, 0.0;  // a row without a positive tolerance keeps weight 1, not an infinite one
  m.set_weights(tol);
  EXPECT_DOUBLE_EQ(m.weight[1], 1.0);
}

TEST(Merit, PowellRuleKeepsTheWeightedPenaltyExact) {
  Merit m;
  Eigen::VectorXd tol(3);
  tol << 5e-3, 5e-4, 5e-3;
  m.set_weights(tol);
  // λ of rows 1 and 2: the clearance row's multiplier needs only a tenth of the penalty per unit weight.
  Eigen::VectorXd lambda(2);
  lambda << 4.0, 1.0;
  m.update(lambda, {1, 2});
  EXPECT_DOUBLE_EQ(m.penalty, 1.5);  // 1.5 × max(4 / 10, 1 / 1)
  for (int k = 0; k < 2; ++k) EXPECT_GT(m.penalty * m.weight[k + 1], lambda[k]);
  // Above the target it decays half-way towards it; below, it jumps up to it.
  m.penalty = 5.5;
  m.update(lambda, {1, 2});
  EXPECT_DOUBLE_EQ(m.penalty, 3.5);
  lambda << 40.0, 1.0;
  m.update(lambda, {1, 2});
  EXPECT_DOUBLE_EQ(m.penalty, 6.0);
}

TEST(Merit, BacktrackStaysInsideTheSafeguards) {
  for (double phi : {1.0 + 1e-9, 1.5, 10.0, 1e6}) {
    const double next = backtrack(1.0, -1.0, 1.0, phi);
    EXPECT_GE(next, 0.1);
    EXPECT_LE(next, 0.5);
  }
  // A quadratic φ(α) = 1 − α + 2α²: its minimiser 0.25 is found from φ(1) = 2.
  EXPECT_NEAR(backtrack(1.0, -1.0, 1.0, 2.0), 0.25, 1e-15);
}

}  // namespace
}  // namespace knotspan::sqp
