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
  // Lever arms (m) from the URDF: upper-arm com 0.2125, forearm com 0.425 + 0.1961, wrist bodies 0.425 +
  // 0.3922.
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

#include "planner/robot/dynamics_derivatives.hpp"

namespace knotspan {
namespace {

TEST(DynamicsDerivatives, MatchCentralDifferencesAndTheMassMatrixOfMujoco) {
  RobotModel robot = RobotModel::load(test::source_path("models/ur5e.urdf"));
  test::MujocoRobot mj(test::source_path("models/ur5e.urdf"));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    JointVector q(6), qd(6), qdd(6), tau(6), tp(6), tm(6);
    for (int i = 0; i < 6; ++i) {
      q[i] = 3.0 * unit(rng);
      qd[i] = 3.0 * unit(rng);
      qdd[i] = 10.0 * unit(rng);
    }
    JointMatrix dq, dqd, dqdd;
    rnea_derivatives(robot, q.data(), qd.data(), qdd.data(), tau.data(), dq, dqd, dqdd);
    JointVector ref(6);
    rnea(robot, q.data(), qd.data(), qdd.data(), ref.data());
    EXPECT_LT((tau - ref).cwiseAbs().maxCoeff(), 1e-10);
    for (int j = 0; j < 6; ++j) {
      for (JointVector* x : {&q, &qd}) {
        const double keep = (*x)[j];
        (*x)[j] = keep + h;
        rnea(robot, q.data(), qd.data(), qdd.data(), tp.data());
        (*x)[j] = keep - h;
        rnea(robot, q.data(), qd.data(), qdd.data(), tm.data());
        (*x)[j] = keep;
        const JointMatrix& d = x == &q ? dq : dqd;
        EXPECT_LT(((tp - tm) / (2 * h) - d.col(j)).cwiseAbs().maxCoeff(), 1e-5) << "column " << j;
      }
    }
    // d tau / d qdd is the joint-space inertia matrix: MuJoCo's, from mj_fullM.
    for (int i = 0; i < 6; ++i) mj.d->qpos[i] = q[i];
    mj_forward(mj.m, mj.d);
    double M[36];
    mj_fullM(mj.m, M, mj.d->qM);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) EXPECT_NEAR(dqdd(i, j), M[6 * i + j], 1e-9);
  }
}

}  // namespace
}  // namespace knotspan
