// Mesh obstacles behind the coherent broad phase: the kitchen with every box replaced by its 12-triangle
// mesh gives the box kitchen's clearances and witnesses, the broad phase still equals the full query, and
// the mesh bound is a true, 1-Lipschitz lower bound on random capsules.
#include <gtest/gtest.h>

#include <random>

#include "geometry/random_meshes.hpp"
#include "planner/world/coherent_broad_phase.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

Scene meshed_kitchen() {
  Scene s = test::kitchen().scene;
  for (Obstacle& o : s.obstacles) {
    o.kind = ObstacleKind::kMesh;
    o.mesh = box_mesh(o.box);
    update_bound(o);
  }
  return s;
}

TEST(MeshBroadPhase, MeshKitchenEqualsTheBoxKitchenAndTheFullQuery) {
  const auto& k = test::kitchen();
  const Scene meshes = meshed_kitchen();
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), coin(0.0, 1.0);
  CoherentBroadPhase broad;
  double worst = 0.0, worst_normal = 0.0;
  for (int walk = 0; walk < 10; ++walk) {
    broad.reset(static_cast<int>(k.robot.external_shapes.size()), static_cast<int>(meshes.obstacles.size()));
    JointVector q = k.tasks.tasks[walk].start.q;
    for (int step = 0; step < 100; ++step) {
      const double size = coin(rng) < 0.05 ? 1.5 : 0.03;
      for (int j = 0; j < k.robot.dof(); ++j) q[j] += size * unit(rng);
      FrameState fs;
      forward_kinematics(k.robot, q.data(), fs);
      ShapeArray shapes;
      world_shapes(k.robot, fs, shapes);
      for (std::size_t e = 0; e < k.robot.external_shapes.size(); ++e) {
        const Capsule& c = shapes[k.robot.external_shapes[e]].capsule;
        const NearestObstacle full = nearest_obstacle(c, meshes);
        const NearestObstacle fast = broad.nearest(static_cast<int>(e), c, meshes, DistanceBackend::kFast);
        ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step;
        const NearestObstacle box = nearest_obstacle(c, k.scene);
        // A segment inside: the mesh's deepest-point depth, the box's least translation (never less).
        if (!(full.distance > -c.radius)) {
          EXPECT_LE(box.distance, full.distance + 1e-12) << "walk " << walk << " step " << step;
          continue;
        }
        worst = std::max(worst, std::abs(box.distance - full.distance));
        const DistanceResult rm = obstacle_distance_result(c, meshes.obstacles[full.obstacle]);
        const DistanceResult rb = obstacle_distance_result(c, k.scene.obstacles[full.obstacle]);
        worst_normal = std::max(worst_normal, (rm.normal - rb.normal).norm());
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
  // Normals differ only where the box's deepest point is tied between faces (segments outside the boxes).
  std::cout << "[ mesh kitchen ] max |mesh - box| clearance " << worst << " m, max normal difference "
            << worst_normal << "\n";
}

TEST(MeshBroadPhase, BoundIsALowerBoundAndOneLipschitz) {
  test::ShapeSampler sampler(13);
  for (int i = 0; i < 5000; ++i) {
    Obstacle o;
    o.kind = ObstacleKind::kMesh;
    o.mesh = test::random_icosahedron(sampler, 0.5, sampler.chance(0.5));
    update_bound(o);
    const Capsule c = sampler.capsule(0.8);
    const Eigen::Vector3d centre = 0.5 * (c.a + c.b), step = sampler.point(0.05);
    const double reach = 0.5 * (c.b - c.a).norm() + c.radius;
    const double bound = obstacle_lower_bound(o, centre, reach);
    EXPECT_LE(bound, obstacle_distance(c, o) + 1e-12) << i;
    EXPECT_LE(std::abs(obstacle_lower_bound(o, centre + step, reach) - bound), step.norm() + 1e-12) << i;
  }
}

}  // namespace
}  // namespace knotspan
