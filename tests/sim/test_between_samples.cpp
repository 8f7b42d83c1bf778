// The reason the sim exists: a spline whose planner samples are all feasible can still collide between them.
// A small thin plate is placed where the wrist-3 capsule crosses it between two consecutive samples, on a
// slow-enough, smooth pan rotation; the 110 sample-only checks pass, the verifier sees the contact.
#include <gtest/gtest.h>

#include "planner/robot/dynamics.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

constexpr int kSamples = 110;  // the planner's u = (i + 0.5) / 110

double sample_time(const SplineTrajectory& s, int i) {
  return s.duration * (i + 0.5) / kSamples;
}

int shape_index(const RobotModel& robot, const std::string& name) {
  for (std::size_t i = 0; i < robot.shapes.size(); ++i)
    if (robot.shapes[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(BetweenSamples, ThinPlateCrossedBetweenTwoFeasibleSamplesIsCaughtOnlyByTheSim) {
  RobotModel robot = test::kitchen().robot;
  // Pan rotation with the wrist-3 capsule standing upright 0.6 m from the pan axis and the other shapes well
  // away from its flange end; a steep but smooth step in the middle of a 13.2 s spline (0.12 s per sample).
  JointVector a(6), b(6);
  a << -2.0, 1.01, -1.27, -0.34, -1.75, 0.0;
  b = a;
  b[0] = 2.0;
  const SplineTrajectory plan =
      test::line_spline(a, b, 13.2, 40, [](double s) { return std::clamp((s - 0.4) / 0.2, 0.0, 1.0); });

  // The two consecutive samples with the largest pan step, and the flange end of the wrist-3 capsule halfway.
  JointVector q(6), qd(6), qdd(6), q_next(6), tau(6);
  int gap = 0;
  double largest = 0.0;
  for (int i = 0; i + 1 < kSamples; ++i) {
    plan.evaluate(sample_time(plan, i), q.data(), nullptr, nullptr);
    plan.evaluate(sample_time(plan, i + 1), q_next.data(), nullptr, nullptr);
    if (q_next[0] - q[0] > largest) largest = q_next[0] - q[0], gap = i;
  }
  plan.evaluate(sample_time(plan, gap), q.data(), nullptr, nullptr);
  plan.evaluate(sample_time(plan, gap + 1), q_next.data(), nullptr, nullptr);
  JointVector q_mid = 0.5 * (q + q_next);
  FrameState fs;
  forward_kinematics(robot, q_mid.data(), fs);
  const Capsule wrist = world_shape(robot, fs, shape_index(robot, "wrist_3")).capsule;
  const Eigen::Vector3d axis_point = robot.base_pose.translation();
  Eigen::Vector3d radial = wrist.b - axis_point;
  radial.z() = 0.0;
  radial.normalize();
  const Eigen::Vector3d tangent = Eigen::Vector3d::UnitZ().cross(radial);

  Scene scene;
  scene.name = "thin_plate";
  scene.base_pose = robot.base_pose;
  Obstacle plate;
  plate.name = "thin_plate";
  plate.kind = ObstacleKind::kBox;
  plate.box.center = wrist.b;
  plate.box.rotation.col(0) = tangent;  // thin across the direction of motion
  plate.box.rotation.col(1) = radial;
  plate.box.rotation.col(2) = Eigen::Vector3d::UnitZ();
  plate.box.half_extents = Eigen::Vector3d(0.001, 0.005, 0.005);
  update_bound(plate);
  scene.obstacles.push_back(plate);

  // Every planner sample is feasible: clearance, joint velocity/acceleration, torque and TCP speed.
  double min_sample_clearance = 1e9;
  for (int i = 0; i < kSamples; ++i) {
    plan.evaluate(sample_time(plan, i), q.data(), qd.data(), qdd.data());
    const ClearanceReport c = clearance(robot, scene, q.data());
    min_sample_clearance = std::min({min_sample_clearance, c.min_external, c.self.distance});
    rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
    forward_kinematics(robot, q.data(), fs);
    ASSERT_LT(tcp_velocity(robot, fs, qd.data()).norm(), robot.tcp_speed_limit) << "sample " << i;
    for (int j = 0; j < 6; ++j) {
      const JointLimits& l = robot.bodies[j].limits;
      ASSERT_LT(std::abs(qd[j]), l.velocity) << "sample " << i;
      ASSERT_LT(std::abs(qdd[j]), l.acceleration) << "sample " << i;
      ASSERT_LT(std::abs(tau[j]), l.effort) << "sample " << i;
    }
  }
  EXPECT_GT(min_sample_clearance, 0.0);
  // ... yet the continuous path goes through the plate.
  const double dense = test::path_clearance(robot, scene, plan, 20000).min;
  ASSERT_LT(dense, -0.02);

  const SimModel sim = SimModel::build(World(robot, scene));
  const VerifyReport r = verify(sim, plan);
  EXPECT_FALSE(r.passed);
  const Violation* hit = r.find(check::kCollision, "scene/thin_plate");
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->subject, "robot/wrist_3 vs scene/thin_plate");
  EXPECT_GT(hit->first_time, sample_time(plan, gap));
  EXPECT_LT(hit->first_time, sample_time(plan, gap + 1));
  EXPECT_GT(hit->worst_value, 0.005);
  // Nothing else about the plan is wrong before MuJoCo meets the plate. MuJoCo's capsule-box contact comes a
  // few steps early here (3.8 mm deep where the exact distance, the planner's and FCL's alike, is +0.17 mm):
  // the verifier reports those steps as the simulator's approximation, and their contact force is what the
  // arm feels first.
  double first_contact = hit->first_time;
  for (const ApproximateContact& a : r.approximate_contacts) {
    EXPECT_EQ(a.subject, hit->subject);
    EXPECT_GT(a.min_exact_distance, 0.0);
    first_contact = std::min(first_contact, a.first_time);
  }
  EXPECT_GT(first_contact, sample_time(plan, gap));
  for (const Violation& v : r.violations)
    if (v.first_time < first_contact) ADD_FAILURE() << v.check << " " << v.subject << " before the contact";
}

}  // namespace
}  // namespace knotspan
