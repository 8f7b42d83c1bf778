// The solver's limits: the true limits times the scale, never tighter than the boundary states need.
#include <gtest/gtest.h>

#include "planner/problem/limits.hpp"
#include "planner/robot/dynamics.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(LimitTightening, ScalesKinematicAndDynamicLimitsAndKeepsPositionsAndClearances) {
  const test::Kitchen& k = test::kitchen();
  const RobotModel& robot = k.robot;
  const LimitSet t = true_limits(robot, 0.01);
  EXPECT_EQ(t.q_lower, robot.lower());
  EXPECT_EQ(t.tau_max, robot.effort_limit());
  EXPECT_DOUBLE_EQ(t.self_min_m, 0.01);
  EXPECT_DOUBLE_EQ(t.external_min_m[robot.external_shapes.size() - 1], 0.01);
  const Task& task = k.tasks.tasks[0];  // rest to rest
  const LimitSet s = tightened_limits(robot, t, 0.9, task.start, task.goal);
  for (int j = 0; j < robot.dof(); ++j) {
    EXPECT_DOUBLE_EQ(s.qd_max[j], 0.9 * t.qd_max[j]);
    EXPECT_DOUBLE_EQ(s.qdd_max[j], 0.9 * t.qdd_max[j]);
    EXPECT_EQ(s.q_lower[j], t.q_lower[j]);
    EXPECT_EQ(s.q_upper[j], t.q_upper[j]);
  }
  EXPECT_DOUBLE_EQ(s.tcp_max, 0.9 * t.tcp_max);
  EXPECT_EQ(s.external_min_m, t.external_min_m);
}

TEST(LimitTightening, NeverBelowWhatTheBoundaryStatesAlreadyUse) {
  const test::Kitchen& k = test::kitchen();
  const RobotModel& robot = k.robot;
  const LimitSet t = true_limits(robot, 0.0);
  BoundaryState start = k.tasks.tasks[5].start, goal = k.tasks.tasks[5].goal;
  start.qd[1] = 0.995 * t.qd_max[1];  // moving at nearly the true limit
  goal.qdd[2] = -0.999 * t.qdd_max[2];
  const LimitSet s = tightened_limits(robot, t, 0.1, start, goal);
  EXPECT_DOUBLE_EQ(s.qd_max[1], 0.995 * t.qd_max[1]);
  EXPECT_DOUBLE_EQ(s.qdd_max[2], 0.999 * t.qdd_max[2]);
  EXPECT_DOUBLE_EQ(s.qd_max[0], 0.1 * t.qd_max[0]);
  // Torque: at least the boundary's own torque (with a 1e-4 allowance), so the ends are never infeasible.
  JointVector tau(robot.dof());
  rnea(robot, goal.q.data(), goal.qd.data(), goal.qdd.data(), tau.data());
  int raised = 0;
  for (int j = 0; j < robot.dof(); ++j) {
    EXPECT_GE(s.tau_max[j], 1.0001 * std::abs(tau[j]) - 1e-12);
    raised += s.tau_max[j] > 0.1 * t.tau_max[j];
  }
  EXPECT_GT(raised, 0);  // gravity alone needs more than a tenth of some joint's limit
}

}  // namespace
}  // namespace knotspan
