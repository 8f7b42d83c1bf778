// Normalised rows (eq. 6): zero exactly at a limit, negative inside, and a standing arm's TCP row is not
// reported as active (one-sided speed normalised over [-v_max, v_max]).
#include <gtest/gtest.h>

#include "planner/problem/sample_evaluation.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

// Rows at q (at rest) against task 0's true limits, with the problem's own evaluation context.
struct Rows {
  TrajectoryProblem problem = test::kitchen_problem(0);
  const SampleContext& ctx = problem.context();
  const LimitSet& lim = problem.true_limits();
  SampleState s;
  SampleValues v;
  std::vector<double> g = std::vector<double>(problem.rows_per_sample());
};

void rows_at(const JointVector& q, Rows& r) {
  for (int j = 0; j < r.problem.dof(); ++j) r.s.q[j] = q[j];
  evaluate_values(r.ctx, r.s, r.v);
  constraint_rows(r.ctx, r.lim, r.s, r.v, r.g.data());
}

TEST(Rows, StandstillTcpRowIsMinusOneAndAtTheLimitZero) {
  const auto& k = test::kitchen();
  Rows r;
  rows_at(k.tasks.tasks[0].start.q, r);
  EXPECT_DOUBLE_EQ(r.v.tcp_speed, 0.0);
  EXPECT_DOUBLE_EQ(r.g[r.ctx.layout.tcp()], -1.0);
  // Scale a joint velocity until the TCP moves at exactly the limit: the row is 0 there.
  r.s.qd[1] = 1.0;
  evaluate_values(r.ctx, r.s, r.v);
  r.s.qd[1] = r.lim.tcp_max / r.v.tcp_speed;
  evaluate_values(r.ctx, r.s, r.v);
  constraint_rows(r.ctx, r.lim, r.s, r.v, r.g.data());
  EXPECT_NEAR(r.g[r.ctx.layout.tcp()], 0.0, 1e-12);
}

TEST(Rows, PositionAndVelocityRowsFollowEquationSix) {
  const auto& k = test::kitchen();
  Rows r;
  rows_at(k.tasks.tasks[0].start.q, r);
  const RowLayout& L = r.ctx.layout;
  r.s.q[2] = r.lim.q_upper[2];
  r.s.qd[3] = -0.5 * r.lim.qd_max[3];
  constraint_rows(r.ctx, r.lim, r.s, r.v, r.g.data());
  EXPECT_NEAR(r.g[L.q(2)], 0.0, 1e-12);
  EXPECT_NEAR(r.g[L.qd(3)], -0.5, 1e-12);
  EXPECT_NEAR(r.g[L.qd(0)], -1.0, 1e-12);
}

}  // namespace
}  // namespace knotspan
