// An occupancy obstacle end to end: one MuJoCo box geom per merged box, at the planner's place and size
// (posed map); the straight line of a kitchen task through a voxel block collides in MuJoCo with it, and a
// plan around the block passes the verifier.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "obstacle_avoidance.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

constexpr double kVoxel = 0.03;

// The kitchen plus a 4x4x4-voxel block (one voxel missing, so it merges into several boxes) around the
// wrist halfway along task 0's line, in a map frame rotated about a tilted axis.
Scene kitchen_with_voxel_block(const RobotModel& robot, const Task& task) {
  Scene scene = test::kitchen().scene;
  const Capsule c = test::wrist_halfway(robot, task);
  std::vector<Eigen::Vector3i> voxels;
  for (int x = -2; x < 2; ++x)
    for (int y = -2; y < 2; ++y)
      for (int z = -2; z < 2; ++z)
        if (!(x == 1 && y == 1 && z == 1)) voxels.emplace_back(x, y, z);
  Obstacle o;
  o.name = "block";
  o.kind = ObstacleKind::kOccupancy;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_EQ(make_voxel_map(voxels, kVoxel, r, 0.5 * (c.a + c.b), o.voxels), "");
  update_bound(o);
  scene.obstacles.push_back(o);
  return scene;
}

TEST(OccupancyObstacle, OneMujocoBoxPerMergedBoxAtThePlannersPlace) {
  const auto& k = test::kitchen();
  const Scene scene = kitchen_with_voxel_block(k.robot, k.tasks.tasks[0]);
  const VoxelMap& map = scene.obstacles.back().voxels;
  ASSERT_GT(map.boxes.size(), 1u);
  const SimModel sim = SimModel::build(World(k.robot, scene));
  const mjModel* m = sim.model();
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  double worst = 0.0;
  for (std::size_t b = 0; b < map.boxes.size(); ++b) {
    const int g = mj_name2id(m, mjOBJ_GEOM, ("scene/block/" + std::to_string(b)).c_str());
    ASSERT_GE(g, 0) << b;
    EXPECT_EQ(m->geom_type[g], mjGEOM_BOX);
    const Eigen::Vector3d pos(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    const Eigen::Vector3d size(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
    worst = std::max(worst, (pos - (map.rotation * map.boxes[b].center + map.position)).norm());
    worst = std::max(worst, (size - map.boxes[b].half).norm());
    worst = std::max(worst, (Eigen::Matrix3d(R) - map.rotation).norm());
  }
  EXPECT_EQ(mj_name2id(m, mjOBJ_GEOM, ("scene/block/" + std::to_string(map.boxes.size())).c_str()), -1);
  mj_deleteData(d);
  EXPECT_LT(worst, 1e-6);  // MJCF numbers are printed with limited digits
}

TEST(OccupancyObstacle, LineHitsTheVoxelsInMujocoAndThePlanGoesAround) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[0];
  const Scene scene = kitchen_with_voxel_block(k.robot, task);
  const SimModel sim = SimModel::build(World(k.robot, scene));
  const SplineTrajectory line = test::line_spline(task.start.q, task.goal.q, 2.0);
  EXPECT_NE(verify(sim, line).find(check::kCollision, "scene/block/"), nullptr);
  test::expect_plan_avoids(k.robot, scene, task, "scene/block");
}

}  // namespace
}  // namespace knotspan
