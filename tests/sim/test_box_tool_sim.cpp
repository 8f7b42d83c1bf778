// Box collision shapes in MuJoCo: the test gripper whose palm is a box (tests/data/tools/box_palm_gripper.yaml)
// gets box geoms exactly where the planner's FK puts its boxes, and kitchen plans made with it in the default
// mode pass the verifier (contacts included: MuJoCo checks the box geoms against the scene and the arm).
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/kinematics.hpp"
#include "planner/robot/self_collision.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"
#include "support/random_configuration.hpp"

namespace knotspan {
namespace {

const World& box_tool_world() {
  static const World w(RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                                   test::source_path("tests/data/tools/box_palm_gripper.yaml")}),
                       test::kitchen().scene);
  return w;
}

TEST(BoxToolSim, BoxGeomsSitWhereThePlannerPutsTheBoxes) {
  const SimModel sim = SimModel::build(box_tool_world());
  const RobotModel& robot = sim.robot();
  const mjModel* m = sim.model();
  SimData data(sim);
  mjData* d = data.get();
  std::mt19937 rng(21);
  double worst_pos = 0.0, worst_rot = 0.0;
  int checked = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const JointVector q = test::random_q(robot, rng);
    for (int i = 0; i < robot.dof(); ++i) d->qpos[sim.qpos_address(i)] = q[i];
    mj_forward(m, d);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    for (std::size_t s = 0; s < robot.shapes.size(); ++s) {
      if (robot.shapes[s].kind != RobotShapeKind::kBox) continue;
      const int g = mj_name2id(m, mjOBJ_GEOM, ("robot/" + robot.shapes[s].name).c_str());
      ASSERT_GE(g, 0) << robot.shapes[s].name;
      EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
      EXPECT_NE(m->geom_contype[g], 0);  // external: meets the scene
      const Box b = world_shape(robot, fs, static_cast<int>(s)).box();
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(m->geom_size[3 * g + k], b.half_extents[k], 1e-12);
      worst_pos = std::max(worst_pos, (b.center - Eigen::Map<Eigen::Vector3d>(d->geom_xpos + 3 * g)).norm());
      // geom_xmat is row-major: its columns are the box axes in the world, as b.rotation's.
      const Eigen::Matrix3d xmat = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
      worst_rot = std::max(worst_rot, (xmat - b.rotation).norm());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 100);
  EXPECT_LT(worst_pos, 1e-9);
  EXPECT_LT(worst_rot, 1e-9);
  // The boxes take part in the self pairs too (with the arm's links beyond the wrist's neighbour).
  int box_pairs = 0;
  for (const auto& [a, b] : robot.self_pairs)
    box_pairs += robot.shapes[a].kind == RobotShapeKind::kBox || robot.shapes[b].kind == RobotShapeKind::kBox;
  EXPECT_GT(box_pairs, 0);
  int pair_geoms = 0;
  for (int p = 0; p < m->npair; ++p)
    pair_geoms += m->geom_type[m->pair_geom1[p]] == mjGEOM_BOX || m->geom_type[m->pair_geom2[p]] == mjGEOM_BOX;
  EXPECT_EQ(pair_geoms, box_pairs);
}

// The kitchen's tasks were made for the bare arm: some end with the tool in the counter. The first four
// whose start and goal leave the tool clear (2 cm from the scene, clear of the arm) are planned.
const std::vector<int>& clear_tasks() {
  static const std::vector<int> tasks = [] {
    const World& world = box_tool_world();
    std::vector<int> out;
    const auto& all = test::kitchen().tasks.tasks;
    for (int i = 0; i < static_cast<int>(all.size()) && out.size() < 4; ++i) {
      bool clear = true;
      for (const JointVector& q : {all[i].start.q, all[i].goal.q}) {
        const ClearanceReport r = clearance(world.robot(), world.scene(), q.data());
        clear = clear && r.min_external > 0.02 && r.self.distance > 0.0;
      }
      if (clear) out.push_back(i);
    }
    return out;
  }();
  return tasks;
}

class BoxToolPlan : public ::testing::TestWithParam<int> {};

TEST_P(BoxToolPlan, DefaultModePlanPassesMuJoCo) {
  const World& world = box_tool_world();
  ASSERT_EQ(clear_tasks().size(), 4u);
  const Task& task = test::kitchen().tasks.tasks[clear_tasks()[GetParam()]];
  // MuJoCo 2.2's box-box contact reports a distance below the exact one near contact (measured: 0.74 mm where
  // the exact distance, FCL's and ours alike, is 1.47 mm - the solver's clearance margin), so a plan that
  // skims a counter at that margin touches it in MuJoCo within the PD tracking error. A 5 mm safety margin
  // keeps the check about the planner, not about MuJoCo's box-box contact.
  ProblemOptions options;
  options.safety_margin_m = 0.005;
  const Plan plan = knotspan::plan(PlanRequest(world, task.start, task.goal, options));
  ASSERT_TRUE(plan.success) << plan.failure_reason;
  EXPECT_GE(test::path_clearance(world.robot(), world.scene(), plan.trajectory, 5000).min, 0.0);
  static const SimModel sim = SimModel::build(world);
  const VerifyReport r = verify(sim, plan.trajectory);
  for (const Violation& v : r.violations)
    ADD_FAILURE() << v.check << " " << v.subject << " at " << v.first_time << " s, worst " << v.worst_value;
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.contact_steps, 0);
}

INSTANTIATE_TEST_SUITE_P(ClearKitchenTasks, BoxToolPlan, ::testing::Values(0, 1, 2, 3));

}  // namespace
}  // namespace knotspan
