// self_distance skips the pairs whose bounding-sphere bound exceeds the nearest pair's exact distance; it
// must still give exactly the full scan's answer (value and first pair attaining it), for capsule arms, a
// 7-joint arm and an arm carrying a tool with boxes, at random configurations (including self-penetrating
// ones).
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "planner/robot/kinematics.hpp"
#include "planner/robot/robot_model.hpp"
#include "planner/robot/self_collision.hpp"
#include "support/random_configuration.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

SelfDistance full_scan(const RobotModel& model, const ShapeArray& shapes) {
  SelfDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < model.self_pairs.size(); ++k) {
    const auto& [i, j] = model.self_pairs[k];
    const double d = distance_value(shapes[i], shapes[j]);
    if (d < best.distance) best = {d, static_cast<int>(k)};
  }
  return best;
}

void expect_equal_to_full_scan(const RobotModel& model, int configurations) {
  ASSERT_FALSE(model.self_pairs.empty());
  std::mt19937 rng(17);
  int penetrating = 0;
  for (int c = 0; c < configurations; ++c) {
    const JointVector q = test::random_q(model, rng);
    FrameState fs;
    forward_kinematics(model, q.data(), fs);
    ShapeArray shapes;
    world_shapes(model, fs, shapes);
    const SelfDistance fast = self_distance(model, shapes), full = full_scan(model, shapes);
    ASSERT_EQ(fast.distance, full.distance) << model.name << " configuration " << c;
    ASSERT_EQ(fast.pair, full.pair) << model.name << " configuration " << c;
    penetrating += full.distance < 0.0;
  }
  // Random configurations of a whole joint range fold the arm into itself now and then: both signs ran.
  EXPECT_GT(penetrating, 0) << model.name;
  EXPECT_LT(penetrating, configurations) << model.name;
}

TEST(SelfDistance, EqualsTheFullScanForEveryShippedKindOfArm) {
  expect_equal_to_full_scan(RobotModel::load(test::source_path("models/ur5e.urdf")), 5000);
  expect_equal_to_full_scan(RobotModel::load(test::source_path("models/panda.urdf")), 5000);
  expect_equal_to_full_scan(
      RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                  test::source_path("tests/data/tools/box_palm_gripper.yaml")}),
      5000);
}

}  // namespace
}  // namespace knotspan
