// A cylinder obstacle end to end: the MJCF geom MuJoCo builds from it, and a plan around a can placed on the
// straight-line path of a kitchen task, executed in MuJoCo without contact.
#include <gtest/gtest.h>

#include "obstacle_avoidance.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

// The kitchen plus a vertical can where the wrist passes halfway along task 0's straight joint-space line.
Scene kitchen_with_can(const RobotModel& robot, const Task& task) {
  Scene scene = test::kitchen().scene;
  const Capsule c = test::wrist_halfway(robot, task);
  Obstacle can;
  can.name = "can";
  can.kind = ObstacleKind::kCylinder;
  can.cylinder = Cylinder{0.5 * (c.a + c.b), Eigen::Vector3d::UnitZ(), 0.04, 0.06};
  update_bound(can);
  scene.obstacles.push_back(can);
  return scene;
}

TEST(CylinderObstacle, BecomesAMujocoCylinderOfTheSameSize) {
  const auto& k = test::kitchen();
  const Scene scene = kitchen_with_can(k.robot, k.tasks.tasks[0]);
  const SimModel sim = SimModel::build(World(k.robot, scene));
  const mjModel* m = sim.model();
  const int g = mj_name2id(m, mjOBJ_GEOM, "scene/can");
  ASSERT_GE(g, 0);
  EXPECT_EQ(m->geom_type[g], mjGEOM_CYLINDER);
  EXPECT_NEAR(m->geom_size[3 * g], 0.04, 1e-12);
  EXPECT_NEAR(m->geom_size[3 * g + 1], 0.06, 1e-12);
  const Eigen::Vector3d pos(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]);
  EXPECT_LT((pos - scene.obstacles.back().cylinder.center).norm(), 1e-12);
}

TEST(CylinderObstacle, PlanGoesAroundTheCanAndPassesMujoco) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[0];
  const Scene scene = kitchen_with_can(k.robot, task);
  test::expect_plan_avoids(k.robot, scene, task, "scene/can");
}

}  // namespace
}  // namespace knotspan
