// The sim model must be the planner's robot: same dynamics, same base pose, same collision geometry.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "support/random_configuration.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "sim/sim_error.hpp"
#include "sim/sim_model.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

using test::random_q;

const SimModel& sim() {
  static const SimModel s = SimModel::build(test::kitchen().world);
  return s;
}

TEST(SimModel, GravityHoldingTorquesEqualPlannerGravityTorques) {
  const RobotModel& robot = sim().robot();
  SimData data(sim());
  mjData* d = data.get();
  std::mt19937 rng(11);
  double worst = 0.0, largest = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_q(robot, rng);
    mj_resetData(sim().model(), d);
    for (int i = 0; i < robot.dof(); ++i) d->qpos[sim().qpos_address(i)] = q[i];
    mj_forward(sim().model(), d);  // qvel = 0: qfrc_bias is the gravity load
    JointVector g(robot.dof());
    gravity_torques(robot, q.data(), g.data());
    for (int i = 0; i < robot.dof(); ++i) {
      worst = std::max(worst, std::abs(d->qfrc_bias[sim().dof_address(i)] - g[i]));
      largest = std::max(largest, std::abs(g[i]));
    }
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(largest, 10.0);  // the poses really load the arm
}

TEST(SimModel, InverseDynamicsEqualsRneaWithAddedGeomsAndBasePose) {
  const RobotModel& robot = sim().robot();
  mjModel* m = mj_copyModel(nullptr, sim().model());
  m->opt.disableflags |= mjDSBL_CONSTRAINT;  // random states may penetrate the kitchen
  mjData* d = mj_makeData(m);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector q = random_q(robot, rng);
    JointVector qd(6), qdd(6), tau(6);
    for (int i = 0; i < 6; ++i) {
      qd[i] = unit(rng) * robot.bodies[i].limits.velocity;
      qdd[i] = unit(rng) * robot.bodies[i].limits.acceleration;
      d->qpos[sim().qpos_address(i)] = q[i];
      d->qvel[sim().dof_address(i)] = qd[i];
      d->qacc[sim().dof_address(i)] = qdd[i];
    }
    mj_inverse(m, d);
    rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
    for (int i = 0; i < 6; ++i)
      worst = std::max(worst, std::abs(tau[i] - d->qfrc_inverse[sim().dof_address(i)]));
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  EXPECT_LT(worst, 1e-6);
}

TEST(SimModel, TcpSiteAndCollisionGeomsSitWhereThePlannerPutsThem) {
  const RobotModel& robot = sim().robot();
  SimData data(sim());
  mjData* d = data.get();
  std::mt19937 rng(2);
  double worst_tcp = 0.0, worst_shape = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q(robot, rng);
    for (int i = 0; i < robot.dof(); ++i) d->qpos[sim().qpos_address(i)] = q[i];
    mj_kinematics(sim().model(), d);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    worst_tcp = std::max(
        worst_tcp,
        (tcp_position(robot, fs) - Eigen::Map<Eigen::Vector3d>(d->site_xpos + 3 * sim().tcp_site())).norm());
    for (std::size_t s = 0; s < robot.shapes.size(); ++s) {
      const int g = mj_name2id(sim().model(), mjOBJ_GEOM, ("robot/" + robot.shapes[s].name).c_str());
      ASSERT_GE(g, 0) << robot.shapes[s].name;
      const Capsule c = world_shape(robot, fs, static_cast<int>(s)).capsule;
      const Eigen::Vector3d mid = 0.5 * (c.a + c.b);
      worst_shape = std::max(worst_shape, (mid - Eigen::Map<Eigen::Vector3d>(d->geom_xpos + 3 * g)).norm());
      EXPECT_DOUBLE_EQ(sim().model()->geom_size[3 * g], robot.shapes[s].radius);
    }
  }
  EXPECT_LT(worst_tcp, 1e-9);
  EXPECT_LT(worst_shape, 1e-9);
}

TEST(SimModel, SceneGeomsMatchObstaclesAndFiltersFollowTheSrdf) {
  const mjModel* m = sim().model();
  const Scene& scene = sim().scene();
  for (const Obstacle& o : scene.obstacles) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("scene/" + o.name).c_str());
    ASSERT_GE(g, 0) << o.name;
    EXPECT_EQ(m->geom_bodyid[g], 0);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(m->geom_pos[3 * g + k], o.box.center[k], 1e-12);
      EXPECT_NEAR(m->geom_size[3 * g + k], o.box.half_extents[k], 1e-12);
    }
    Eigen::Matrix3d r;
    mjtNum mat[9];
    mju_quat2Mat(mat, m->geom_quat + 4 * g);
    for (int k = 0; k < 9; ++k) r(k / 3, k % 3) = mat[k];
    EXPECT_LT((r - o.box.rotation).norm(), 1e-9) << o.name;
  }
  EXPECT_EQ(m->npair, static_cast<int>(sim().robot().self_pairs.size()));
  EXPECT_GT(m->npair, 0);
  // Filtering by bits: robot-scene yes; robot-robot and scene-scene never.
  auto collide = [&](int a, int b) {
    return (m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]);
  };
  const int shoulder = mj_name2id(m, mjOBJ_GEOM, "robot/shoulder");
  const int wrist = mj_name2id(m, mjOBJ_GEOM, "robot/wrist_3");
  const int base = mj_name2id(m, mjOBJ_GEOM, "robot/base");
  const int top = mj_name2id(m, mjOBJ_GEOM, "scene/cupboard_top");
  const int shelf = mj_name2id(m, mjOBJ_GEOM, "scene/cupboard_shelf");
  EXPECT_TRUE(collide(wrist, top));
  EXPECT_FALSE(collide(shoulder, wrist));
  EXPECT_FALSE(collide(top, shelf));
  EXPECT_FALSE(collide(base, top));  // self-only shape
  for (int g = 0; g < m->ngeom; ++g) {
    if (!sim().is_robot_geom(g) && !sim().is_scene_geom(g)) {
      EXPECT_FALSE(collide(g, top)) << sim().geom_name(g);
    }
  }
  EXPECT_EQ(m->nu, 6);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_TRUE(m->actuator_ctrllimited[a]);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], sim().robot().bodies[a].limits.effort);
  }
}

TEST(SimModel, WrittenXmlReloadsToTheSameModel) {
  const std::string dir = test::temp_dir("sim_xml");
  const std::string path = dir + "/model.xml";
  sim().write_xml(path);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nbody, sim().model()->nbody);
  EXPECT_EQ(m->ngeom, sim().model()->ngeom);
  for (int i = 0; i < m->nbody; ++i) EXPECT_DOUBLE_EQ(m->body_mass[i], sim().model()->body_mass[i]);
  EXPECT_GE(mj_name2id(m, mjOBJ_CAMERA, "overview"), 0);
  mj_deleteModel(m);
  std::filesystem::remove_all(dir);
}

// models/ur5e.urdf with its <mujoco> element replaced by `element` (empty: none), beside copies of its side
// file and SRDF, so RobotModel::load finds them.
std::string ur5e_urdf_with_mujoco_element(const std::string& element) {
  const std::string dir = test::temp_dir("sim_urdf");
  for (const char* f : {"ur5e.collision.yaml", "ur5e.srdf"})
    std::filesystem::copy_file(test::source_path(std::string("models/") + f), dir + "/" + f);
  std::ifstream in(test::source_path("models/ur5e.urdf"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto a = text.find("<mujoco>", text.find("<robot")), b = text.find("</mujoco>");
  EXPECT_NE(a, std::string::npos);
  text.replace(a, b + std::string("</mujoco>").size() - a, element);
  std::ofstream(dir + "/ur5e.urdf") << text;
  return dir + "/ur5e.urdf";
}

TEST(SimModel, UrdfWithoutOrWithContraryMujocoCompilerElementBuildsTheSameModel) {
  for (const std::string& element :
       {std::string(""), std::string("<mujoco><compiler fusestatic=\"true\" discardvisual=\"true\" "
                                     "angle=\"degree\"/></mujoco>")}) {
    RobotModel robot = RobotModel::load(ur5e_urdf_with_mujoco_element(element));
    SimModel s = SimModel::build(World(robot, test::kitchen().scene));
    const mjModel* m = s.model();
    EXPECT_EQ(m->nbody, sim().model()->nbody) << element;
    EXPECT_EQ(m->ngeom, sim().model()->ngeom) << element;
    for (int j = 0; j < m->njnt; ++j) {
      EXPECT_NEAR(m->jnt_range[2 * j], sim().model()->jnt_range[2 * j], 1e-12) << element;
      EXPECT_NEAR(m->jnt_range[2 * j + 1], sim().model()->jnt_range[2 * j + 1], 1e-12) << element;
    }
    for (int i = 0; i < m->nbody; ++i)
      EXPECT_NEAR(m->body_mass[i], sim().model()->body_mass[i], 1e-12) << element;
  }
}

TEST(SimModel, RejectsTimestepAboveTwoMilliseconds) {
  SimOptions o;
  o.timestep_s = 5e-3;
  EXPECT_THROW(SimModel::build(test::kitchen().world, o), SimError);
}

TEST(SimModel, MujocoErrorsThrowInsteadOfWaitingForEnter) {
  install_mujoco_handlers();
  EXPECT_THROW(mju_error("deliberate"), SimError);
}

}  // namespace
}  // namespace knotspan
