// evaluate_values_near_joint (the hybrid rule's finite difference in one joint, reusing the reference's
// frames, shapes and distances before that joint) must give exactly what a full re-evaluation of the
// reference's pair and obstacles gives: the gradients of spdup2/spdup3 and every plan with them depend on it
// bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "planner/problem/sample_evaluation.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/world/clearance.hpp"
#include "support/kitchen.hpp"
#include "support/random_configuration.hpp"

namespace knotspan {
namespace {

// Everything recomputed from scratch at s, for the reference's worst self pair and nearest obstacles.
SampleValues full_near(const SampleContext& ctx, const SampleState& s, const SampleValues& ref) {
  const RobotModel& robot = *ctx.robot;
  SampleValues v;
  forward_kinematics(robot, s.q.data(), v.fs);
  rnea(robot, v.fs, s.qd.data(), s.qdd.data(), v.tau.data());
  v.tcp_speed = tcp_velocity(robot, v.fs, s.qd.data()).norm();
  world_shapes(robot, v.fs, v.shapes);
  if (ref.self.pair >= 0) {
    const auto& [i, j] = robot.self_pairs[ref.self.pair];
    v.self = {distance_value(v.shapes[i], v.shapes[j]), ref.self.pair};
  }
  for (int e = 0; e < ctx.layout.n_external; ++e) {
    const int k = ref.external[e].obstacle;
    if (k >= 0)
      v.external[e] = {obstacle_distance(v.shapes[robot.external_shapes[e]], ctx.scene->obstacles[k], ctx.backend), k};
  }
  return v;
}

TEST(ValuesNearJoint, EqualTheFullReEvaluationForEveryJoint) {
  const TrajectoryProblem problem = test::kitchen_problem(0);
  const SampleContext& ctx = problem.context();
  const RobotModel& robot = problem.robot();
  const Families all{true, true, true, true};
  std::mt19937 rng(5);
  std::normal_distribution<double> rate(0.0, 2.0);
  std::uniform_real_distribution<double> step(-0.05, 0.05);
  long moved_distances = 0, kept_distances = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SampleState s;
    const JointVector q = test::random_q(robot, rng);
    for (int j = 0; j < robot.dof(); ++j) {
      s.q[j] = q[j];
      s.qd[j] = rate(rng);
      s.qdd[j] = 5.0 * rate(rng);
    }
    SampleValues ref;
    evaluate_values(ctx, s, ref);
    for (int j = 0; j < robot.dof(); ++j) {
      SampleState p = s;
      p.q[j] += step(rng);
      p.qd[j] += step(rng);  // the hybrid rule also steps q̇ and q̈ of the same joint
      const SampleValues full = full_near(ctx, p, ref);
      SampleValues fast;
      evaluate_values_near_joint(ctx, p, ref, all, j, fast);
      for (int i = 0; i < robot.dof(); ++i) {
        ASSERT_EQ(fast.tau[i], full.tau[i]) << "trial " << trial << " joint " << j;
        ASSERT_EQ(fast.fs.p[i], full.fs.p[i]);
        ASSERT_EQ(fast.fs.R[i], full.fs.R[i]);
        ASSERT_EQ(fast.fs.R_parent[i], full.fs.R_parent[i]);  // RNEA reads them
        ASSERT_EQ(fast.fs.axis_world[i], full.fs.axis_world[i]);
      }
      ASSERT_EQ(fast.tcp_speed, full.tcp_speed);
      if (ref.self.pair >= 0) {
        ASSERT_EQ(fast.self.distance, full.self.distance);
        ASSERT_EQ(fast.self.pair, full.self.pair);
      }
      for (int e = 0; e < ctx.layout.n_external; ++e) {
        if (ref.external[e].obstacle < 0) continue;
        ASSERT_EQ(fast.external[e].distance, full.external[e].distance) << "shape " << e << " joint " << j;
        ASSERT_EQ(fast.external[e].obstacle, full.external[e].obstacle);
        (full.external[e].distance == ref.external[e].distance ? kept_distances : moved_distances)++;
      }
    }
  }
  // Both branches ran: shapes before the moved joint kept their distance, the others moved.
  EXPECT_GT(kept_distances, 1000);
  EXPECT_GT(moved_distances, 1000);
}

}  // namespace
}  // namespace knotspan
