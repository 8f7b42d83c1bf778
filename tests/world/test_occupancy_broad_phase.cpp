// The occupancy obstacle behind the broad phases: its bound (signed distance to the map's oriented bounding
// box minus the reach) is a lower bound and 1-Lipschitz in the capsule's centre, and the coherent broad phase
// gives nearest_obstacle()'s answers on the shipped tabletop scan.
#include <gtest/gtest.h>

#include <random>

#include "planner/world/clearance.hpp"
#include "planner/world/coherent_broad_phase.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

const Scene& scan() {
  static const Scene s = Scene::load(std::string(KNOTSPAN_SOURCE_DIR) + "/scenes/tabletop_cloud.yaml");
  return s;
}

TEST(OccupancyBroadPhase, BoundIsALipschitzLowerBound) {
  const Obstacle& o = scan().obstacles.at(0);
  ASSERT_EQ(o.kind, ObstacleKind::kOccupancy);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    Capsule c;
    c.a = Eigen::Vector3d(0.4 + 0.8 * u(rng), 0.8 * u(rng), 0.3 + 0.4 * u(rng));
    c.b = c.a + 0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.radius = 0.03 + 0.02 * u(rng);
    const Eigen::Vector3d centre = 0.5 * (c.a + c.b);
    const double reach = 0.5 * (c.b - c.a).norm() + c.radius;
    const double bound = obstacle_lower_bound(o, centre, reach);
    EXPECT_LE(bound, obstacle_distance(c, o) + 1e-12) << i;
    const Eigen::Vector3d other = centre + 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    EXPECT_LE(std::abs(obstacle_lower_bound(o, other, reach) - bound), (other - centre).norm() + 1e-12) << i;
  }
}

TEST(OccupancyBroadPhase, CoherentEqualsFullQueryAlongPaths) {
  Scene scene = scan();
  Obstacle ball;  // a second obstacle, so the broad phase has something to choose between
  ball.name = "ball";
  ball.kind = ObstacleKind::kSphere;
  ball.sphere = {Eigen::Vector3d(0.3, 0.3, 0.4), 0.05};
  update_bound(ball);
  scene.obstacles.push_back(ball);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CoherentBroadPhase broad;
  for (int path = 0; path < 40; ++path) {
    broad.reset(1, static_cast<int>(scene.obstacles.size()));
    Capsule c;
    c.a = Eigen::Vector3d(0.4 + 0.4 * u(rng), 0.5 * u(rng), 0.25 + 0.2 * u(rng));
    c.b = c.a + Eigen::Vector3d(0.1, 0.05, 0.0);
    c.radius = 0.04;
    const Eigen::Vector3d step = 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int s = 0; s < 60; ++s) {
      c.a += step;
      c.b += step;
      const NearestObstacle full = nearest_obstacle(c, scene);
      const NearestObstacle coherent = broad.nearest(0, c, scene, DistanceBackend::kFast);
      ASSERT_EQ(coherent.distance, full.distance) << path << " " << s;
    }
  }
}

}  // namespace
}  // namespace knotspan
