// A tool in MuJoCo: the MJCF carries its mass (inverse dynamics equal RNEA with the payload), its TCP site
// and collision geoms sit where the planner puts them, and a plan keeps the tool out of an obstacle only the
// tool would hit, passing the verifier with contacts checked.
#include <gtest/gtest.h>

#include <random>

#include "support/random_configuration.hpp"
#include "obstacle_avoidance.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/robot/kinematics.hpp"
#include "sim/sim_model.hpp"
#include "inverse_dynamics_gap.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

using test::random_q;

const World& gripper_world() {
  static const World w(RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                                   test::source_path("models/tools/gripper_2f85.yaml")}),
                       test::kitchen().scene);
  return w;
}

const SimModel& sim() {
  static const SimModel s = SimModel::build(gripper_world());
  return s;
}

// The same comparison as SimModel.InverseDynamicsEqualsRneaWithAddedGeomsAndBasePose, with the tool: the
// payload must change the torques (by more than MuJoCo's round-off) and both sides must change alike.
TEST(ToolSim, InverseDynamicsEqualsRneaWithThePayload) {
  const auto [worst, payload] = test::inverse_dynamics_gap(sim(), test::kitchen().robot, 6);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(payload, 1.0);  // N m: the 0.925 kg gripper is felt
}

TEST(ToolSim, TcpSiteAndToolGeomsSitWhereThePlannerPutsThem) {
  const RobotModel& robot = sim().robot();
  const mjModel* m = sim().model();
  const int tool_body = mj_name2id(m, mjOBJ_BODY, "gripper_2f85");
  ASSERT_GE(tool_body, 0);
  EXPECT_NEAR(m->body_mass[tool_body], 0.925, 1e-12);
  int visual = 0;
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == tool_body && m->geom_group[g] == kRobotVisualGroup) {
      ++visual;
      EXPECT_EQ(m->geom_contype[g] | m->geom_conaffinity[g], 0);  // drawn, never colliding
    }
  EXPECT_EQ(visual, 3);
  SimData data(sim());
  mjData* d = data.get();
  std::mt19937 rng(3);
  double worst_tcp = 0.0, worst_shape = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = random_q(robot, rng);
    for (int i = 0; i < robot.dof(); ++i) d->qpos[sim().qpos_address(i)] = q[i];
    mj_kinematics(m, d);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    worst_tcp = std::max(
        worst_tcp,
        (tcp_position(robot, fs) - Eigen::Map<Eigen::Vector3d>(d->site_xpos + 3 * sim().tcp_site())).norm());
    for (std::size_t s = 0; s < robot.shapes.size(); ++s) {
      if (!robot.shapes[s].on_tool) continue;
      const int g = mj_name2id(m, mjOBJ_GEOM, ("robot/" + robot.shapes[s].name).c_str());
      ASSERT_GE(g, 0) << robot.shapes[s].name;
      EXPECT_EQ(m->geom_bodyid[g], tool_body);
      EXPECT_NE(m->geom_contype[g], 0);  // external: meets the scene
      const Capsule c = world_shape(robot, fs, static_cast<int>(s)).capsule;
      worst_shape = std::max(worst_shape,
                             (0.5 * (c.a + c.b) - Eigen::Map<Eigen::Vector3d>(d->geom_xpos + 3 * g)).norm());
    }
  }
  EXPECT_LT(worst_tcp, 1e-9);
  EXPECT_LT(worst_shape, 1e-9);
}

// A ball just beyond the left fingertip halfway along task 0's straight line: 17 mm into the finger, far from
// the bare arm. The plan must bend around it and MuJoCo must see no contact with it.
TEST(ToolSim, PlanKeepsTheToolOutOfAnObstacleOnlyTheToolWouldHit) {
  const RobotModel& robot = gripper_world().robot();
  const RobotModel& bare = test::kitchen().robot;
  const Task& task = test::kitchen().tasks.tasks[0];
  const JointVector mid = 0.5 * (task.start.q + task.goal.q);
  FrameState fs;
  forward_kinematics(robot, mid.data(), fs);
  Obstacle ball;
  ball.name = "tool_only";
  ball.kind = ObstacleKind::kSphere;
  ball.sphere = Sphere{link_pose(robot, fs, robot.tool_link) * Eigen::Vector3d(0, 0.0425, 0.165), 0.025};
  update_bound(ball);
  Scene only_ball;
  only_ball.obstacles.push_back(ball);
  // Nearest approach to the ball along the line (scene distance only, not the self distance).
  auto nearest = [&](const RobotModel& r) {
    const SplineTrajectory line = test::line_spline(task.start.q, task.goal.q, 2.0);
    double d = 1e9;
    JointVector q(6);
    for (int i = 0; i <= 2000; ++i) {
      line.evaluate(line.duration * i / 2000, q.data(), nullptr, nullptr);
      d = std::min(d, clearance(r, only_ball, q.data()).min_external);
    }
    return d;
  };
  EXPECT_GT(nearest(bare), 0.05);  // the bare arm passes it by
  EXPECT_LT(nearest(robot), -0.01);
  Scene scene = test::kitchen().scene;
  scene.obstacles.push_back(ball);
  test::expect_plan_avoids(robot, scene, task, "scene/tool_only");
}

}  // namespace
}  // namespace knotspan
