// The joint-count study's 3-joint arm (tests/data/arm3/: the UR5e with its wrist joints fixed at 0) is what
// it claims to be, and plans its tabletop tasks: fixed joints lumped into their parent bodies must move and
// weigh exactly like moving joints held at 0, and a plan must pass MuJoCo.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/request/task_set.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "planner/world/world.hpp"
#include "sim/verifier.hpp"
#include "support/random_configuration.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

RobotModel arm3() {
  return RobotModel::load(RobotFiles{test::source_path("tests/data/arm3/arm3.urdf"), "", "", ""});
}
RobotModel ur5e() { return RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "", ""}); }

TEST(Arm3, IsTheUr5eWithItsWristHeldAtZero) {
  const RobotModel a = arm3(), u = ur5e();
  ASSERT_EQ(a.dof(), 3);
  EXPECT_EQ(a.tcp_speed_limit, u.tcp_speed_limit);
  EXPECT_EQ(a.external_shapes.size(), u.external_shapes.size());
  // The rigid wrist's capsules now share the forearm's body: their pairs with the forearm are constant and
  // dropped (15 self pairs on the UR5e, 13 here).
  EXPECT_EQ(a.self_pairs.size(), 13u);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    const JointVector q3 = test::random_q(a, rng);
    JointVector q6 = JointVector::Zero(6), qd6 = JointVector::Zero(6), qdd6 = JointVector::Zero(6);
    JointVector qd3(3), qdd3(3), tau3(3), tau6(6);
    for (int j = 0; j < 3; ++j) {
      q6[j] = q3[j];
      qd6[j] = qd3[j] = 3.0 * U(rng);
      qdd6[j] = qdd3[j] = 13.0 * U(rng);
    }
    FrameState fa, fu;
    forward_kinematics(a, q3.data(), fa);
    forward_kinematics(u, q6.data(), fu);
    EXPECT_LT((tcp_position(a, fa) - tcp_position(u, fu)).norm(), 1e-12);
    rnea(a, q3.data(), qd3.data(), qdd3.data(), tau3.data());
    rnea(u, q6.data(), qd6.data(), qdd6.data(), tau6.data());
    // Torques reach ~150 N m; the lumped inertia is summed in another order than the chain's.
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(tau3[j], tau6[j], 1e-9 * (1.0 + std::abs(tau6[j]))) << j;
  }
}

TEST(Arm3, PlansATabletopTaskThatPassesMujoco) {
  const World world = World::load(RobotFiles{test::source_path("tests/data/arm3/arm3.urdf"), "", "", ""},
                                  test::source_path("scenes/tabletop.yaml"));
  const TaskSet tasks =
      TaskSet::load(test::source_path("tests/data/arm3/tabletop_tasks_arm3.yaml"), world.robot());
  ASSERT_EQ(tasks.tasks.size(), 20u);
  const SimModel sim = SimModel::build(world);
  for (int index : {0, 18}) {  // 18: start 3 to a goal 4.4 mm from the crate
    const Task& t = tasks.tasks[index];
    TrajectoryProblem problem(world, t.start, t.goal, ProblemOptions{});
    const Plan p = plan(problem, PlanOptions{});
    ASSERT_TRUE(p.success) << index << ": " << p.failure_reason;
    const VerifyReport r = verify(sim, p.trajectory);
    for (const Violation& v : r.violations)
      ADD_FAILURE() << index << ": " << v.check << " " << v.subject << " at " << v.first_time << " s";
    EXPECT_TRUE(r.passed) << index;
    EXPECT_EQ(r.contact_steps, 0) << index;
  }
}

}  // namespace
}  // namespace knotspan
