// The joints' drives (side file joint_dynamics; robot_model.hpp JointDrive) are the same numbers in planning and
// in MuJoCo: RNEA plus armature qdd + viscous qd equals MuJoCo's inverse dynamics of the built model (its joints'
// armature and damping), RNEA's derivatives match central differences with them and their d tau / d qdd is
// MuJoCo's inertia matrix with the armature on its diagonal, and the Coulomb friction is kept as headroom below
// the effort limit. A side file that says nothing keeps the paper's model exactly.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "cli/cli_support.hpp"
#include "planner/problem/limits.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/dynamics_derivatives.hpp"
#include "planner/util/errors.hpp"
#include "inverse_dynamics_gap.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

// The shipped drives file with viscous and Coulomb friction added, in a folder of its own.
std::string side_with_friction() {
  const std::string dir = test::model_copies("joint_dynamics");
  const std::string side = dir + "/ur5e_drives.collision.yaml";
  std::filesystem::copy_file(test::source_path("models/ur5e_drives.collision.yaml"), side,
                             std::filesystem::copy_options::overwrite_existing);
  test::edit_file(side, "  armature: {default: 0.1}    # kg m^2\n",
                  "  armature: {default: 0.1, wrist_3_joint: 0.04}\n  viscous_friction: {default: 0.8}\n"
                  "  coulomb_friction: {default: 1.5, shoulder_lift_joint: 4.0}\n");
  return side;
}

RobotModel load(const std::string& side) {
  return RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), side, "", ""});
}

TEST(JointDynamics, TheSideFileLoadsEveryJointsDrive) {
  const RobotModel r = load(side_with_friction());
  ASSERT_EQ(r.dof(), 6);
  EXPECT_EQ(r.bodies[5].drive.armature_kgm2, 0.04);
  EXPECT_EQ(r.bodies[0].drive.armature_kgm2, 0.1);
  EXPECT_EQ(r.bodies[2].drive.viscous_nms, 0.8);
  EXPECT_EQ(r.bodies[1].drive.coulomb_nm, 4.0);
  EXPECT_NE(r.drive_source.find("Menagerie"), std::string::npos);
  const RobotModel paper = RobotModel::load(test::source_path("models/ur5e.urdf"));
  for (const Body& b : paper.bodies) EXPECT_FALSE(b.drive.any());
  EXPECT_TRUE(paper.drive_source.empty());
}

TEST(JointDynamics, MujocoRunsTheSameArmatureAndDamping) {
  const RobotModel with = load(side_with_friction());
  const RobotModel without = RobotModel::load(test::source_path("models/ur5e.urdf"));
  const SimModel sim = SimModel::build(World(with, test::kitchen().scene));
  // Constraints are off in the comparison, so MuJoCo's frictionloss (a constraint) is not in it, as RNEA
  // leaves Coulomb friction out.
  const auto [worst, effect] = test::inverse_dynamics_gap(sim, without, 21);
  EXPECT_LT(worst, 1e-6);  // N m
  EXPECT_GT(effect, 1.0);  // the drives are felt
  const mjModel* m = sim.model();
  for (int i = 0; i < with.dof(); ++i) {
    EXPECT_EQ(m->dof_armature[sim.dof_address(i)], with.bodies[i].drive.armature_kgm2);
    EXPECT_EQ(m->dof_damping[sim.dof_address(i)], with.bodies[i].drive.viscous_nms);
    EXPECT_EQ(m->dof_frictionloss[sim.dof_address(i)], with.bodies[i].drive.coulomb_nm);
  }
}

TEST(JointDynamics, DerivativesMatchCentralDifferencesWithTheDrives) {
  const RobotModel robot = load(side_with_friction());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q(6), qd(6), qdd(6), tau(6), tp(6), tm(6);
    for (int i = 0; i < 6; ++i) q[i] = 3.0 * unit(rng), qd[i] = 3.0 * unit(rng), qdd[i] = 10.0 * unit(rng);
    JointMatrix dq, dqd, dqdd;
    rnea_derivatives(robot, q.data(), qd.data(), qdd.data(), tau.data(), dq, dqd, dqdd);
    JointVector ref(6);
    rnea(robot, q.data(), qd.data(), qdd.data(), ref.data());
    EXPECT_LT((tau - ref).cwiseAbs().maxCoeff(), 1e-10);
    for (int j = 0; j < 6; ++j)
      for (JointVector* x : {&q, &qd, &qdd}) {
        const double keep = (*x)[j];
        (*x)[j] = keep + h;
        rnea(robot, q.data(), qd.data(), qdd.data(), tp.data());
        (*x)[j] = keep - h;
        rnea(robot, q.data(), qd.data(), qdd.data(), tm.data());
        (*x)[j] = keep;
        const JointMatrix& d = x == &q ? dq : x == &qd ? dqd : dqdd;
        EXPECT_LT(((tp - tm) / (2 * h) - d.col(j)).cwiseAbs().maxCoeff(), 1e-5) << "column " << j;
      }
  }
}

TEST(JointDynamics, CoulombFrictionIsHeadroomBelowTheEffortLimit) {
  const RobotModel robot = load(side_with_friction());
  const LimitSet t = true_limits(robot, 0.0);
  for (int i = 0; i < robot.dof(); ++i)
    EXPECT_DOUBLE_EQ(t.tau_max[i], robot.bodies[i].limits.effort - robot.bodies[i].drive.coulomb_nm);
}

TEST(JointDynamics, ABadDriveIsRefusedNamingTheFieldAndJoint) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  viscous_friction: {default: 0.8}\n", "  viscous_friction: {default: -0.8}\n"},
      {"  viscous_friction: {default: 0.8}\n", "  viscous_friction: {elbow: 0.8}\n"},
      {"  coulomb_friction: {default: 1.5, shoulder_lift_joint: 4.0}\n", "  coulomb_friction: {default: 30}\n"},
      {"  source: \"estimate:", "  source: \"\"\n  # \""},
  };
  const std::vector<std::string> names = {"viscous_friction.default: must be >= 0", "unknown joint 'elbow'",
                                          "leaves none of its", "source: must say where"};
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string side = side_with_friction();
    test::edit_file(side, cases[k].first, cases[k].second);
    try {
      load(side);
      ADD_FAILURE() << "accepted: " << cases[k].second;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(names[k]), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("joint_dynamics"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace knotspan
