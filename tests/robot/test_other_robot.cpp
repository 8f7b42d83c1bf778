// Nothing about the UR5e is compiled in: a different serial chain (3 joints, other axes and limits) loads
// from its own URDF + side file + SRDF, matches MuJoCo, and plans around an obstacle.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "planner/world/clearance.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "robot/mujoco_fixture.hpp"

namespace knotspan {
namespace {

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="arm3">
  <mujoco><compiler angle="radian" fusestatic="false" discardvisual="false" inertiafromgeom="false"/></mujoco>
  <link name="base"/>
  <link name="l1"><inertial><mass value="2.0"/><origin xyz="0 0 0.05"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial></link>
  <link name="l2"><inertial><mass value="1.5"/><origin xyz="0.15 0 0" rpy="0 1.5707963 0"/>
    <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.002"/></inertial></link>
  <link name="l3"><inertial><mass value="0.8"/><origin xyz="0.12 0.01 0"/>
    <inertia ixx="0.004" ixy="0.0005" ixz="0" iyy="0.005" iyz="0" izz="0.003"/></inertial></link>
  <link name="tip"/>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="80" velocity="2"/></joint>
  <joint name="pitch" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1" rpy="1.5707963 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="60" velocity="2"/></joint>
  <joint name="elbow" type="continuous"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0" rpy="0 0 0.3"/><axis xyz="0 0.6 0.8"/><limit effort="30" velocity="3"/></joint>
  <joint name="tool" type="fixed"><parent link="l3"/><child link="tip"/><origin xyz="0.25 0 0"/></joint>
</robot>
)";

const char* kSide = R"(srdf: arm3.srdf
base_link: base
tip_link: tip
tcp: {link: tip, speed_limit: 1.5}
acceleration_limits: {default: 8.0, elbow: 12.0}
capsules:
  - {name: upper, link: l2, p1: [0, 0, 0], p2: [0.3, 0, 0], radius: 0.04}
  - {name: fore, link: l3, p1: [0, 0, 0], p2: [0.25, 0, 0], radius: 0.03}
spheres:
  - {name: column, link: l1, center: [0, 0, 0.05], radius: 0.05, self_only: true}
)";

const char* kSrdf =
    R"(<robot name="arm3"><disable_collisions link1="l2" link2="l3" reason="Adjacent"/>
  <disable_collisions link1="l1" link2="l2" reason="Adjacent"/></robot>)";

std::string write_robot() {
  const std::string dir = test::temp_dir("arm3");
  std::ofstream(dir + "/arm3.urdf") << kUrdf;
  std::ofstream(dir + "/arm3.collision.yaml") << kSide;
  std::ofstream(dir + "/arm3.srdf") << kSrdf;
  return dir + "/arm3.urdf";
}

TEST(OtherRobot, LoadsWithItsOwnLimitsAndCollisionModel) {
  RobotModel r = RobotModel::load(write_robot());
  ASSERT_EQ(r.dof(), 3);
  EXPECT_EQ(r.joint_names(), (std::vector<std::string>{"yaw", "pitch", "elbow"}));
  EXPECT_DOUBLE_EQ(r.bodies[2].limits.acceleration, 12.0);
  EXPECT_TRUE(std::isinf(r.bodies[2].limits.upper));  // continuous
  EXPECT_DOUBLE_EQ(r.tcp_speed_limit, 1.5);
  EXPECT_EQ(r.external_shapes.size(), 2u);
  ASSERT_EQ(r.self_pairs.size(),
            1u);  // column vs fore: both adjacent pairs are disabled
}

TEST(OtherRobot, KinematicsAndDynamicsMatchMujoco) {
  const std::string urdf = write_robot();
  RobotModel r = RobotModel::load(urdf);
  test::MujocoRobot mj(urdf);
  ASSERT_EQ(mj.m->nv, 3);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    JointVector q(3), qd(3), qdd(3), tau(3);
    for (int i = 0; i < 3; ++i) {
      q[i] = 2.0 * U(rng);
      qd[i] = 2.0 * U(rng);
      qdd[i] = 8.0 * U(rng);
      mj.d->qpos[i] = q[i];
      mj.d->qvel[i] = qd[i];
      mj.d->qacc[i] = qdd[i];
    }
    mj_inverse(mj.m, mj.d);
    rnea(r, q.data(), qd.data(), qdd.data(), tau.data());
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], mj.d->qfrc_inverse[i], 1e-6);
    FrameState fs;
    forward_kinematics(r, q.data(), fs);
    const int tip = mj_name2id(mj.m, mjOBJ_BODY, "tip");
    EXPECT_LT((tcp_position(r, fs) - Eigen::Map<Eigen::Vector3d>(mj.d->xpos + 3 * tip)).norm(), 1e-9);
  }
}

TEST(OtherRobot, PlansAroundAnObstacle) {
  RobotModel r = RobotModel::load(write_robot());
  Scene scene;
  Obstacle ball;
  ball.name = "ball";
  ball.kind = ObstacleKind::kSphere;
  ball.sphere = {Eigen::Vector3d(0.35, 0.0, 0.45), 0.08};
  update_bound(ball);
  scene.obstacles.push_back(ball);
  JointVector a(3), b(3);
  a << -1.2, 0.3, 0.4;
  b << 1.2, 0.3, 0.4;
  const JointVector mid = 0.5 * (a + b);
  ASSERT_LT(clearance(r, scene, mid.data()).min_external, 0.0) << "the straight line must hit the ball";
  TrajectoryProblem problem(r, scene, BoundaryState::at_rest(a), BoundaryState::at_rest(b), ProblemOptions{});
  for (Method m : {Method::kSpdup3, Method::kAnalytic}) {
    PlanOptions o;
    o.solver.method = m;
    Plan p = plan(problem, o);
    EXPECT_TRUE(p.success) << method_name(m) << ": " << p.failure_reason;
    EXPECT_GE(p.check.min_clearance_m, -kClearanceTolerance);
  }
}

}  // namespace
}  // namespace knotspan
