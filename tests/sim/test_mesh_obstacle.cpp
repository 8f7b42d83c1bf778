// A mesh obstacle end to end: the MJCF mesh geom MuJoCo builds from it (same triangles, same place), and a
// plan around a block, given as a 12-triangle mesh, on the straight-line path of a kitchen task, executed
// in MuJoCo without contact. DISABLED_ benchmark (run with --gtest_also_run_disabled_tests): kitchen tasks
// planned with one kitchen box, then all fourteen, as meshes against the same boxes.
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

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

double plan_seconds(const Scene& scene, int tasks, int* successes) {
  const auto& k = test::kitchen();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < tasks; ++i) {
    const Task& task = k.tasks.tasks[9 * i % k.tasks.tasks.size()];
    TrajectoryProblem problem(k.robot, scene, task.start, task.goal, ProblemOptions{});
    *successes += knotspan::plan(problem, PlanOptions{}).success;
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(MeshObstacle, DISABLED_PlanningTimeMeshAgainstBoxes) {
  const Scene& boxes = test::kitchen().scene;
  Scene one = boxes, all = boxes;
  const int counter = boxes.obstacle_index("counter_body");
  one.obstacles[counter] = as_mesh(boxes.obstacles[counter]);
  for (Obstacle& o : all.obstacles) o = as_mesh(o);
  const int tasks = 8;
  int ok_boxes = 0, ok_one = 0, ok_all = 0;
  const double t_boxes = plan_seconds(boxes, tasks, &ok_boxes);
  const double t_one = plan_seconds(one, tasks, &ok_one);
  const double t_all = plan_seconds(all, tasks, &ok_all);
  std::cout << "[ mesh bench ] " << tasks << " kitchen tasks: boxes " << t_boxes << " s (" << ok_boxes
            << " ok), counter_body as mesh " << t_one << " s (" << ok_one << " ok, x" << t_one / t_boxes
            << "), all 14 as meshes " << t_all << " s (" << ok_all << " ok, x" << t_all / t_boxes << ")\n";
}

}  // namespace
}  // namespace knotspan
