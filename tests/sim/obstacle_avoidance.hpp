#pragma once
// The shared shape of the obstacle-kind tests: an obstacle placed where the wrist passes halfway along a
// task's straight joint-space line, and the check that the plan leaves that line and passes MuJoCo.
#include <gtest/gtest.h>

#include <string>

#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan::test {

// The wrist_3 capsule at the middle of `task`'s straight joint-space line.
inline Capsule wrist_halfway(const RobotModel& robot, const Task& task) {
  const JointVector mid = 0.5 * (task.start.q + task.goal.q);
  FrameState fs;
  forward_kinematics(robot, mid.data(), fs);
  int wrist = 0;
  while (robot.shapes[wrist].name != "wrist_3") ++wrist;
  return world_shape(robot, fs, wrist).capsule;
}

// The straight line hits `scene` by more than 1 cm; the plan does not (at 5000 samples), and MuJoCo finds no
// violation and no contact with the geoms named `geom_prefix`.
inline void expect_plan_avoids(const RobotModel& robot, const Scene& scene, const Task& task,
                               const std::string& geom_prefix) {
  const World world(robot, scene);
  const SplineTrajectory line = line_spline(task.start.q, task.goal.q, 2.0);
  ASSERT_LT(path_clearance(world.robot(), scene, line, 2000).min, -0.01);
  const Plan plan = knotspan::plan(PlanRequest(world, task.start, task.goal));
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_GE(path_clearance(world.robot(), scene, plan.trajectory, 5000).min, 0.0);
  const VerifyReport r = verify(SimModel::build(world), plan.trajectory);
  EXPECT_TRUE(r.passed) << (r.violations.empty()
                                ? ""
                                : r.violations.front().check + " " + r.violations.front().subject);
  EXPECT_EQ(r.find(check::kCollision, geom_prefix), nullptr);
}

}  // namespace knotspan::test
