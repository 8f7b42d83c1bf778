// The coherent broad phase must give exactly nearest_obstacle()'s answers along any sequence of
// configurations: smooth walks (where it skips most obstacles) and jumps (where stale bounds must not hide
// the nearest obstacle).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "planner/world/coherent_broad_phase.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

// One step of a random walk in joint space (mostly small steps, sometimes a jump) and the shapes placed
// there.
ShapeArray walk_step(const RobotModel& robot, JointVector& q, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), coin(0.0, 1.0);
  const double size = coin(rng) < 0.05 ? 1.5 : 0.03;
  for (int j = 0; j < robot.dof(); ++j) q[j] += size * unit(rng);
  FrameState fs;
  forward_kinematics(robot, q.data(), fs);
  ShapeArray shapes;
  world_shapes(robot, fs, shapes);
  return shapes;
}

TEST(CoherentBroadPhase, EqualsTheFullQueryAlongWalksAndJumps) {
  const auto& k = test::kitchen();
  const RobotModel& robot = k.robot;
  std::mt19937_64 rng(11);
  CoherentBroadPhase broad;
  long queries = 0, ties = 0;
  for (int walk = 0; walk < 40; ++walk) {
    broad.reset(static_cast<int>(robot.external_shapes.size()), static_cast<int>(k.scene.obstacles.size()));
    JointVector q = k.tasks.tasks[walk % k.tasks.tasks.size()].start.q;
    for (int step = 0; step < 200; ++step) {
      const ShapeArray shapes = walk_step(robot, q, rng);
      for (std::size_t e = 0; e < robot.external_shapes.size(); ++e) {
        const RobotShape& c = shapes[robot.external_shapes[e]];
        const NearestObstacle full = nearest_obstacle(c, k.scene);
        const NearestObstacle fast = broad.nearest(static_cast<int>(e), c, k.scene, DistanceBackend::kFast);
        ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step << " shape " << e;
        if (fast.obstacle != full.obstacle) {  // an exact tie: both obstacles are at that distance
          ASSERT_EQ(obstacle_distance(c, k.scene.obstacles[fast.obstacle]), full.distance);
          ++ties;
        }
        ++queries;
      }
    }
  }
  EXPECT_EQ(queries, 40L * 200 * static_cast<long>(robot.external_shapes.size()));
  EXPECT_LT(ties, queries / 100);
}

// With `far`, a shape whose nearest obstacle is within far gets the exact answer; one farther off gets
// the exact answer or "none within far", and mostly the latter (the point of it).
TEST(CoherentBroadPhase, FarQueriesAreExactWithinFarAndNoneBeyond) {
  const auto& k = test::kitchen();
  const RobotModel& robot = k.robot;
  std::mt19937_64 rng(12);
  CoherentBroadPhase broad;
  long beyond = 0, skipped = 0, within = 0;
  for (int walk = 0; walk < 40; ++walk) {
    broad.reset(static_cast<int>(robot.external_shapes.size()), static_cast<int>(k.scene.obstacles.size()));
    JointVector q = k.tasks.tasks[walk % k.tasks.tasks.size()].start.q;
    const double far = walk % 2 ? 0.0115 : 0.05;
    for (int step = 0; step < 200; ++step) {
      const ShapeArray shapes = walk_step(robot, q, rng);
      for (std::size_t e = 0; e < robot.external_shapes.size(); ++e) {
        const RobotShape& c = shapes[robot.external_shapes[e]];
        const NearestObstacle full = nearest_obstacle(c, k.scene);
        const NearestObstacle fast =
            broad.nearest(static_cast<int>(e), c, k.scene, DistanceBackend::kFast, far);
        if (full.distance <= far) {
          ++within;
          ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step << " shape " << e;
          ASSERT_GE(fast.obstacle, 0);
        } else {
          ++beyond;
          if (fast.obstacle < 0) {
            ++skipped;
            ASSERT_TRUE(std::isinf(fast.distance));
          } else {
            ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step << " shape " << e;
          }
        }
      }
    }
  }
  EXPECT_GT(within, 1000);
  EXPECT_GT(skipped, beyond * 8 / 10);
}

// Robot shapes that are boxes (tools, grippers) take the centre-bound path of the far test: a box turning
// about its centre through the kitchen, exact within far, "none within" only beyond it.
TEST(CoherentBroadPhase, FarQueriesOfATurningBoxAreExactWithinFar) {
  const auto& k = test::kitchen();
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  CoherentBroadPhase broad;
  long within = 0, skipped = 0;
  for (int walk = 0; walk < 40; ++walk) {
    broad.reset(1, static_cast<int>(k.scene.obstacles.size()));
    Eigen::Vector3d p(0.4 * unit(rng), -0.6 + 0.3 * unit(rng), 0.3 + 0.3 * unit(rng));
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    for (int step = 0; step < 200; ++step) {
      p += 0.01 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      angles += 0.05 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(angles.x(), Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(angles.y(), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(angles.z(), Eigen::Vector3d::UnitZ()))
                                    .toRotationMatrix();
      RobotShape box;
      box.set_box(p, R, Eigen::Vector3d(0.04, 0.02, 0.08));
      const NearestObstacle full = nearest_obstacle(box, k.scene);
      const NearestObstacle fast = broad.nearest(0, box, k.scene, DistanceBackend::kFast, 0.02);
      if (full.distance <= 0.02) {
        ++within;
        ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step;
      } else if (fast.obstacle < 0) {
        ++skipped;
      } else {
        ASSERT_EQ(fast.distance, full.distance) << "walk " << walk << " step " << step;
      }
    }
  }
  EXPECT_GT(within, 100);
  EXPECT_GT(skipped, 100);
}

// is_clear along a sequence (the path search's edges) gives the single query's answer at every point.
TEST(CoherentBroadPhase, IsClearAlongASequenceEqualsTheSingleQuery) {
  const auto& k = test::kitchen();
  const RobotModel& robot = k.robot;
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<double> need(robot.external_shapes.size(), 0.0015);
  long clear = 0, blocked = 0;
  for (int walk = 0; walk < 60; ++walk) {
    CoherentBroadPhase broad;
    broad.reset(static_cast<int>(robot.external_shapes.size()), static_cast<int>(k.scene.obstacles.size()));
    JointVector q = k.tasks.tasks[walk % k.tasks.tasks.size()].start.q;
    for (int step = 0; step < 150; ++step) {
      for (int j = 0; j < robot.dof(); ++j) q[j] += 0.02 * unit(rng);
      const bool single = is_clear(robot, k.scene, q.data(), 0.001, need.data());
      const bool along =
          is_clear(robot, k.scene, q.data(), 0.001, need.data(), DistanceBackend::kFast, broad);
      ASSERT_EQ(along, single) << "walk " << walk << " step " << step;
      (single ? clear : blocked) += 1;
    }
  }
  EXPECT_GT(clear, 1000);
  EXPECT_GT(blocked, 100);
}

TEST(CoherentBroadPhase, EmptySceneHasNoNearestObstacle) {
  const auto& k = test::kitchen();
  Scene empty;
  CoherentBroadPhase broad;
  broad.reset(1, 0);
  FrameState fs;
  forward_kinematics(k.robot, k.tasks.tasks[0].start.q.data(), fs);
  const Capsule c = world_shape(k.robot, fs, k.robot.external_shapes[0]).capsule;
  const NearestObstacle n = broad.nearest(0, c, empty, DistanceBackend::kFast);
  EXPECT_EQ(n.obstacle, -1);
  EXPECT_TRUE(std::isinf(n.distance));
}

}  // namespace
}  // namespace knotspan
