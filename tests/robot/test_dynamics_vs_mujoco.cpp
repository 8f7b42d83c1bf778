// RNEA against MuJoCo's inverse dynamics of the same URDF (armature and damping zero).
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "robot/mujoco_fixture.hpp"

namespace knotspan {
namespace {

TEST(DynamicsVsMujoco, RneaEqualsMjInverseFor1000RandomStates) {
  RobotModel robot = RobotModel::load(test::source_path("models/ur5e.urdf"));
  test::MujocoRobot mj(test::source_path("models/ur5e.urdf"));
  ASSERT_EQ(mj.m->nv, robot.dof());
  for (int j = 0; j < mj.m->nv; ++j) {
    ASSERT_EQ(mj.m->dof_armature[j], 0.0);
    ASSERT_EQ(mj.m->dof_damping[j], 0.0);
  }
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q(6), qd(6), qdd(6), tau(6);
    for (int i = 0; i < 6; ++i) {
      const JointLimits& l = robot.bodies[i].limits;
      q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
      qd[i] = unit(rng) * l.velocity;
      qdd[i] = unit(rng) * l.acceleration;
      mj.d->qpos[i] = q[i];
      mj.d->qvel[i] = qd[i];
      mj.d->qacc[i] = qdd[i];
    }
    mj_inverse(mj.m, mj.d);
    rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(tau[i] - mj.d->qfrc_inverse[i]));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(DynamicsVsMujoco, GravityTorquesAtZeroMatchHandComputation) {
  // At q = 0 the arm is stretched out horizontally; shoulder-lift and elbow hold every mass beyond them.
  // Lever arms (m) from the URDF: upper-arm com 0.2125, forearm com 0.425 + 0.1961, wrist bodies 0.425 + 0.3922.
  RobotModel robot = RobotModel::load(test::source_path("models/ur5e.urdf"));
  const double g = 9.81;
  const double wrists = 1.219 + 1.219 + 0.1879;
  const double shoulder_lift = -g * (8.393 * 0.2125 + 2.275 * (0.425 + 0.1961) + wrists * (0.425 + 0.3922));
  const double elbow = -g * (2.275 * 0.1961 + wrists * 0.3922);
  JointVector q = JointVector::Zero(6), tau(6);
  gravity_torques(robot, q.data(), tau.data());
  EXPECT_NEAR(tau[1], shoulder_lift, 1e-9);  // -52.4089 N m
  EXPECT_NEAR(tau[2], elbow, 1e-9);          // -14.4796 N m
  EXPECT_NEAR(tau[0], 0.0, 1e-12);           // vertical axis: gravity has no moment
}

}  // namespace
}  // namespace knotspan
