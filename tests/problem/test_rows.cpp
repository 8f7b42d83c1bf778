// Normalised rows (eq. 6): zero exactly at a limit, negative inside, and a standing arm's TCP row is not
// reported as active (one-sided speed normalised over [-v_max, v_max]).
#include <gtest/gtest.h>

#include "planner/problem/sample_evaluation.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

struct Rows {
  SampleContext ctx;
  LimitSet lim;
  SampleState s;
  SampleValues v;
  std::vector<double> g;
};

Rows rows_at(const JointVector& q) {
  const auto& k = test::kitchen();
  Rows r{SampleContext{&k.robot, &k.scene,
                       RowLayout{k.robot.dof(), static_cast<int>(k.robot.external_shapes.size())}},
         {},
         {},
         {},
         {}};
  r.lim.q_lower = k.robot.lower();
  r.lim.q_upper = k.robot.upper();
  r.lim.qd_max = k.robot.velocity_limit();
  r.lim.qdd_max = k.robot.acceleration_limit();
  r.lim.tau_max = k.robot.effort_limit();
  r.lim.tcp_max = k.robot.tcp_speed_limit;
  for (int j = 0; j < k.robot.dof(); ++j) r.s.q[j] = q[j];
  r.g.resize(r.ctx.layout.rows());
  evaluate_values(r.ctx, r.s, r.v);
  constraint_rows(r.ctx, r.lim, r.s, r.v, r.g.data());
  return r;
}

TEST(Rows, StandstillTcpRowIsMinusOneAndAtTheLimitZero) {
  const auto& k = test::kitchen();
  Rows r = rows_at(k.tasks.tasks[0].start.q);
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
  Rows r = rows_at(k.tasks.tasks[0].start.q);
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
