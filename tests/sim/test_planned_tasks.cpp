// Planned kitchen tasks in MuJoCo: a plan passes verification; the same plan replayed 1.6x faster is caught,
// on the joint and at the time the plan itself predicts.
#include <gtest/gtest.h>

#include "planner/robot/dynamics.hpp"
#include "planner/solve/planner.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

struct Planned {
  SplineTrajectory trajectory;
  bool success = false;
};

const Planned& planned_task(int index) {
  static std::map<int, Planned> cache;
  auto it = cache.find(index);
  if (it != cache.end()) return it->second;
  TrajectoryProblem problem = test::kitchen_problem(index);
  Plan p = plan(problem, PlanOptions{});
  return cache[index] = Planned{p.trajectory, p.success};
}

class PlannedTask : public ::testing::TestWithParam<int> {};

TEST_P(PlannedTask, ExecutesAndPassesWithZeroContactsAndNoSaturation) {
  const Planned& p = planned_task(GetParam());
  ASSERT_TRUE(p.success);
  static const SimModel sim = SimModel::build(test::kitchen().world);
  VerifyReport r = verify(sim, p.trajectory);
  for (const Violation& v : r.violations)
    ADD_FAILURE() << v.check << " " << v.subject << " at " << v.first_time << " s, worst " << v.worst_value;
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.contact_steps, 0);
  EXPECT_EQ(r.max_penetration, 0.0);
  for (const JointSummary& j : r.joints) EXPECT_EQ(j.saturated_steps, 0) << j.joint;
  EXPECT_LE(r.max_tcp_tracking_error, 1e-3);
  EXPECT_TRUE(r.execution.goal_reached);
}

TEST_P(PlannedTask, ReplayedSixtyPercentFasterIsFlaggedOnThePredictedJointAndTime) {
  const Planned& p = planned_task(GetParam());
  ASSERT_TRUE(p.success);
  const auto& k = test::kitchen();
  SplineTrajectory fast = p.trajectory;
  fast.duration /= 1.6;  // velocities x1.6, accelerations x2.56: a time-optimal plan must break a limit
  // What the plan predicts: the first joint whose scaled velocity or torque (planner RNEA) crosses its limit.
  int joint = -1;
  double when = 0.0;
  const char* kind = "";
  JointVector q(6), qd(6), qdd(6), tau(6);
  for (int i = 0; i <= 20000 && joint < 0; ++i) {
    const double t = fast.duration * i / 20000;
    fast.evaluate(t, q.data(), qd.data(), qdd.data());
    rnea(k.robot, q.data(), qd.data(), qdd.data(), tau.data());
    for (int j = 0; j < 6 && joint < 0; ++j) {
      const JointLimits& l = k.robot.bodies[j].limits;
      if (std::abs(tau[j]) > l.effort * (1.0 + 1e-3))
        kind = check::kTorque;
      else if (std::abs(qd[j]) > l.velocity * (1.0 + 1e-3))
        kind = check::kVelocity;
      else
        continue;
      joint = j;
      when = t;
    }
  }
  ASSERT_GE(joint, 0) << "the scaled plan breaks no torque or velocity limit";
  static const SimModel sim = SimModel::build(k.world);
  VerifyReport r = verify(sim, fast);
  EXPECT_FALSE(r.passed);
  // The verifier's first torque or speed violation is the predicted one (afterwards saturation makes the
  // executed motion leave the plan, so later violations are consequences).
  const Violation* first = nullptr;
  for (const Violation& v : r.violations)
    if ((v.check == std::string(check::kTorque) || v.check == std::string(check::kVelocity)) &&
        (!first || v.first_time < first->first_time))
      first = &v;
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->check, kind);
  EXPECT_EQ(first->subject, k.robot.bodies[joint].joint_name);
  EXPECT_NEAR(first->first_time, when, 0.01);
  EXPECT_GT(first->ratio, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Kitchen, PlannedTask, ::testing::Values(0, 11, 27));

}  // namespace
}  // namespace knotspan
