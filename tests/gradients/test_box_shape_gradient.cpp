// The analytic collision rows use d(dist)/dq = n^T J_a(p_a) (- n^T J_b(p_b) for a self pair): the witness
// point on each shape, fixed to its body, moved by the point Jacobian along the normal. For a box shape on a
// link (the test gripper's palm and pad, tests/data/tools/box_palm_gripper.yaml) that must equal the central
// difference of the distance itself, apart and penetrating, against the kitchen and against the arm.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/kinematics.hpp"
#include "planner/robot/self_collision.hpp"
#include "planner/world/clearance.hpp"
#include "planner/world/world.hpp"
#include "support/kitchen.hpp"
#include "support/random_configuration.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

constexpr double kStep = 1e-6;        // rad
constexpr double kTolerance = 1e-5;   // m/rad
constexpr double kKink = 1e-4;        // one-sided differences this far apart: a kink within the step, skipped

const World& box_tool_world() {
  static const World w(RobotModel::load(RobotFiles{test::source_path("models/ur5e.urdf"), "", "",
                                                   test::source_path("tests/data/tools/box_palm_gripper.yaml")}),
                       test::kitchen().scene);
  return w;
}

// Compares the analytic gradient of f (through the witnesses) with central differences; returns how many
// joints were compared.
template <typename Distance, typename Analytic>
int compare(const RobotModel& robot, JointVector q, const Distance& f, const Analytic& analytic, bool* penetrating) {
  FrameState fs;
  forward_kinematics(robot, q.data(), fs);
  const double d0 = f(fs);
  *penetrating = d0 < 0.0;
  const JointVector g = analytic(fs);
  int compared = 0;
  for (int j = 0; j < robot.dof(); ++j) {
    JointVector qp = q, qm = q;
    qp[j] += kStep;
    qm[j] -= kStep;
    FrameState fp, fm;
    forward_kinematics(robot, qp.data(), fp);
    forward_kinematics(robot, qm.data(), fm);
    const double dp = f(fp), dm = f(fm);
    if (std::abs((dp - d0) - (d0 - dm)) / kStep > kKink) continue;
    EXPECT_NEAR(g[j], (dp - dm) / (2 * kStep), kTolerance) << "joint " << j << " distance " << d0;
    ++compared;
  }
  return compared;
}

JointVector witness_gradient(const RobotModel& robot, const FrameState& fs, int body, const Eigen::Vector3d& p,
                             const Eigen::Vector3d& n) {
  PointJacobian J;
  point_jacobian(robot, fs, body, p, J);
  JointVector g(robot.dof());
  for (int j = 0; j < robot.dof(); ++j) g[j] = n.dot(J.col(j));
  return g;
}

TEST(BoxShapeGradient, ObstacleDistanceGradientIsTheWitnessJacobian) {
  const World& w = box_tool_world();
  const RobotModel& robot = w.robot();
  std::mt19937 rng(17);
  int compared = 0, penetrating_pairs = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const JointVector q = test::random_q(robot, rng);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    for (int s : robot.external_shapes) {
      if (robot.shapes[s].kind != RobotShapeKind::kBox) continue;
      const NearestObstacle near = nearest_obstacle(world_shape(robot, fs, s), w.scene());
      if (near.obstacle < 0 || near.distance > 0.3) continue;
      const Obstacle& o = w.scene().obstacles[near.obstacle];
      bool pen = false;
      compared += compare(
          robot, q, [&](const FrameState& f) { return obstacle_distance(world_shape(robot, f, s), o); },
          [&](const FrameState& f) {
            const DistanceResult r = obstacle_distance_result(world_shape(robot, f, s), o);
            return witness_gradient(robot, f, robot.shapes[s].body, r.point_a, r.normal);
          },
          &pen);
      penetrating_pairs += pen;
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(penetrating_pairs, 10);
}

TEST(BoxShapeGradient, SelfDistanceGradientIsTheDifferenceOfWitnessJacobians) {
  const RobotModel& robot = box_tool_world().robot();
  std::mt19937 rng(18);
  int compared = 0, penetrating_pairs = 0, box_box = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const JointVector q = test::random_q(robot, rng);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    for (const auto& [a, b] : robot.self_pairs) {
      if (robot.shapes[a].kind != RobotShapeKind::kBox && robot.shapes[b].kind != RobotShapeKind::kBox) continue;
      const double d = distance_value(world_shape(robot, fs, a), world_shape(robot, fs, b));
      // Penetrating pairs too: box-box and box-capsule are both minus the least separating translation,
      // differentiated through the exit direction and the witness points.
      const bool both_boxes =
          robot.shapes[a].kind == RobotShapeKind::kBox && robot.shapes[b].kind == RobotShapeKind::kBox;
      if (d > 0.3) continue;
      bool pen = false;
      const int c = compare(
          robot, q,
          [&](const FrameState& f) { return distance_value(world_shape(robot, f, a), world_shape(robot, f, b)); },
          [&](const FrameState& f) {
            const DistanceResult r = distance(world_shape(robot, f, a), world_shape(robot, f, b));
            JointVector g = witness_gradient(robot, f, robot.shapes[a].body, r.point_a, r.normal);
            g -= witness_gradient(robot, f, robot.shapes[b].body, r.point_b, r.normal);
            return g;
          },
          &pen);
      compared += c;
      penetrating_pairs += pen;
      box_box += c > 0 && both_boxes;
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_GT(penetrating_pairs, 20);
  std::cout << "[ gradient ] self pairs with a box: " << compared << " joints compared, " << penetrating_pairs
            << " penetrating pairs, " << box_box << " box-box pairs\n";
}

}  // namespace
}  // namespace knotspan
