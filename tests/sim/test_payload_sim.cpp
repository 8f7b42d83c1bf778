// A declared payload (planner/robot/payload.hpp) in planning and in MuJoCo: both sides carry the same mass at
// the same place (MuJoCo's inverse dynamics equal RNEA, with and without a tool in front of the payload), and
// at rest the torques it adds are the closed form J^T m g of its centre of mass, whose Jacobian is taken by
// central differences of forward kinematics.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/robot/payload.hpp"
#include "sim/sim_model.hpp"
#include "inverse_dynamics_gap.hpp"
#include "sim_fixture.hpp"
#include "support/random_configuration.hpp"

namespace knotspan {
namespace {

using test::random_q;

Payload box_payload() {
  Payload p;
  p.mass_kg = 3.0;
  p.com_m = Eigen::Vector3d(0.02, -0.01, 0.08);
  // A 0.1 x 0.06 x 0.04 m solid box, tilted by a rotation: every product of inertia is non-zero.
  const double a = 0.1, b = 0.06, c = 0.04;
  const Eigen::Vector3d diag(b * b + c * c, a * a + c * c, a * a + b * b);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  p.inertia_kgm2 = R * (p.mass_kg / 12.0 * diag).asDiagonal() * R.transpose();
  return p;
}

World world_with(const std::string& tool, const Payload& payload) {
  RobotFiles files{test::source_path("models/ur5e.urdf"), "", "", tool};
  return World(RobotModel::load(files, payload), test::kitchen().scene);
}

std::pair<double, double> compare(const World& with, const World& without) {
  return test::inverse_dynamics_gap(SimModel::build(with), without.robot(), 8);
}

TEST(PayloadSim, InverseDynamicsEqualsRneaWithThePayloadAtTheTcp) {
  const auto [worst, effect] = compare(world_with("", box_payload()), world_with("", Payload{}));
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(effect, 5.0);  // N m: 3 kg at the flange is felt
}

TEST(PayloadSim, InverseDynamicsEqualsRneaWithThePayloadAtAToolsTcp) {
  const std::string gripper = test::source_path("models/tools/gripper_2f85.yaml");
  const auto [worst, effect] = compare(world_with(gripper, box_payload()), world_with(gripper, Payload{}));
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(effect, 5.0);
}

TEST(PayloadSim, APointMassBuildsInMujocoAndStillAgrees) {
  Payload point;  // MuJoCo refuses a zero inertia: the builder gives it 1e-9 kg m^2 (mjcf_builder.cpp)
  point.mass_kg = 1.5;
  point.com_m = Eigen::Vector3d(0.0, 0.0, 0.05);
  const auto [worst, effect] = compare(world_with("", point), world_with("", Payload{}));
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(effect, 2.0);
}

TEST(PayloadSim, AtRestItAddsTheGravityTorqueOfItsCentreOfMass) {
  const Payload p = box_payload();
  const World with = world_with("", p), without = world_with("", Payload{});
  const RobotModel& loaded = with.robot();
  const RobotModel& bare = without.robot();
  std::mt19937 rng(9);
  const JointVector zero = JointVector::Zero(6);
  for (int trial = 0; trial < 20; ++trial) {
    const JointVector q = random_q(bare, rng);
    // The payload's centre of mass in the world, from forward kinematics of the bare robot's TCP frame.
    auto com_at = [&](const JointVector& x) {
      FrameState fs;
      forward_kinematics(bare, x.data(), fs);
      const Eigen::Isometry3d tcp_link = link_pose(bare, fs, bare.tcp_link);
      return Eigen::Vector3d(tcp_link * (bare.tcp_point + p.com_m));
    };
    Eigen::Matrix<double, 3, Eigen::Dynamic> J(3, 6);
    const double h = 1e-6;
    for (int i = 0; i < 6; ++i) {
      JointVector a = q, b = q;
      a[i] += h;
      b[i] -= h;
      J.col(i) = (com_at(a) - com_at(b)) / (2 * h);
    }
    JointVector tau(6), tau_bare(6);
    rnea(loaded, q.data(), zero.data(), zero.data(), tau.data());
    rnea(bare, q.data(), zero.data(), zero.data(), tau_bare.data());
    // Holding a weight m g (force -m g on the arm) takes tau = -J^T (m g).
    const Eigen::VectorXd expected = -J.transpose() * (p.mass_kg * bare.gravity);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(tau[i] - tau_bare[i], expected[i], 1e-6) << "joint " << i;
  }
}

}  // namespace
}  // namespace knotspan
