// A mesh obstacle end to end: the MJCF mesh geom MuJoCo builds from it (same triangles, same place), and a
// plan around a block, given as a 12-triangle mesh, on the straight-line path of a kitchen task, executed
// in MuJoCo without contact. What meshes cost is measured by the benchmark, not here:
// `knotspan bench --scene scenes/kitchen_mesh.yaml` against scenes/kitchen.yaml (scripts/make_kitchen_mesh.py).
#include <gtest/gtest.h>

#include "obstacle_avoidance.hpp"
#include "planner/robot/kinematics.hpp"
#include "planner/solve/planner.hpp"
#include "sim/sim_model.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

Obstacle as_mesh(const Obstacle& box_obstacle) {
  Obstacle o = box_obstacle;
  o.kind = ObstacleKind::kMesh;
  o.mesh = box_mesh(box_obstacle.box);
  update_bound(o);
  return o;
}

// The kitchen plus a rotated block (as a mesh) where the wrist passes halfway along task 0's line.
Scene kitchen_with_block(const RobotModel& robot, const Task& task) {
  Scene scene = test::kitchen().scene;
  const Capsule c = test::wrist_halfway(robot, task);
  Obstacle block;
  block.name = "block";
  block.kind = ObstacleKind::kBox;
  block.box.center = 0.5 * (c.a + c.b);
  block.box.rotation = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  block.box.half_extents = Eigen::Vector3d(0.04, 0.05, 0.06);
  scene.obstacles.push_back(as_mesh(block));
  return scene;
}

TEST(MeshObstacle, BecomesAMujocoMeshWithTheSameVertices) {
  const auto& k = test::kitchen();
  const Scene scene = kitchen_with_block(k.robot, k.tasks.tasks[0]);
  const SimModel sim = SimModel::build(World(k.robot, scene));
  const mjModel* m = sim.model();
  const int g = mj_name2id(m, mjOBJ_GEOM, "scene/block");
  ASSERT_GE(g, 0);
  EXPECT_EQ(m->geom_type[g], mjGEOM_MESH);
  const int id = m->geom_dataid[g];
  ASSERT_GE(id, 0);
  EXPECT_EQ(m->mesh_vertnum[id], 8);
  // MuJoCo stores the vertices in the mesh's inertial frame and places the geom there: mapping them back to
  // the world must give the planner's vertices (in some order).
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const Mesh& ours = scene.obstacles.back().mesh;
  Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
  const Eigen::Vector3d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
  double worst = 0.0;
  for (int v = 0; v < m->mesh_vertnum[id]; ++v) {
    const float* f = m->mesh_vert + 3 * (m->mesh_vertadr[id] + v);
    const Eigen::Vector3d world = R * Eigen::Vector3d(f[0], f[1], f[2]) + p;
    double nearest = 1e9;
    for (const Eigen::Vector3d& w : ours.vertices) nearest = std::min(nearest, (w - world).norm());
    worst = std::max(worst, nearest);
  }
  mj_deleteData(d);
  EXPECT_LT(worst, 1e-6);  // MuJoCo keeps vertices as float
}

TEST(MeshObstacle, PlanGoesAroundTheBlockAndPassesMujoco) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[0];
  const Scene scene = kitchen_with_block(k.robot, task);
  test::expect_plan_avoids(k.robot, scene, task, "scene/block");
}

}  // namespace
}  // namespace knotspan
