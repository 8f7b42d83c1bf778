// The clearance tube (sim/clearance_tube.hpp): the plant study's tracking rule. Checked against FCL's
// distances: a shape moved by its deviation comes no nearer to anything than that deviation, the tube holds
// the clearances FCL measures at the plan, and a robot inside its tube touches nothing.
#include <gtest/gtest.h>

#include <random>

#include "planner/geometry/fcl_distance.hpp"
#include "planner/solve/planner.hpp"
#include "sim/clearance_tube.hpp"
#include "sim/plant_study.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

const SimModel& kitchen_sim() {
  static const SimModel sim = SimModel::build(World(test::kitchen().robot, test::kitchen().scene));
  return sim;
}

const SplineTrajectory& kitchen_plan() {
  static const SplineTrajectory planned = [] {
    const Plan p = plan(test::kitchen_problem(5), PlanOptions{});
    EXPECT_TRUE(p.success) << p.failure_reason;
    return p.trajectory;
  }();
  return planned;
}

Eigen::Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return scale * Eigen::Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Matrix3d random_rotation(std::mt19937& rng, double max_angle) {
  const Eigen::Vector3d axis = random_vector(rng, 1.0).normalized();
  return Eigen::AngleAxisd(std::uniform_real_distribution<double>(-max_angle, max_angle)(rng), axis)
      .toRotationMatrix();
}

RobotShape random_shape(std::mt19937& rng, bool box) {
  if (box) return RobotShape(Box{random_vector(rng, 0.3), random_rotation(rng, M_PI), 0.02 * Eigen::Vector3d::Ones() + random_vector(rng, 0.01).cwiseAbs()});
  Capsule c;
  c.a = random_vector(rng, 0.3);
  c.b = c.a + random_vector(rng, 0.15);
  c.radius = 0.01 + 0.04 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  return RobotShape(c);
}

double fcl_value(const RobotShape& s, const Box& obstacle) {
  return s.kind == RobotShapeKind::kCapsule ? fcl_distance(s.capsule, obstacle).distance
                                            : fcl_distance(s.box(), obstacle).distance;
}

TEST(ClearanceTube, AShapeMovedByItsDeviationComesNoNearerToAnythingThanThat) {
  // The rule's premise, for both robot shape kinds, against FCL: |d(moved, X) - d(planned, X)| <= deviation.
  // Motions from sub-millimetre to large, obstacles at a few millimetres to decimetres.
  std::mt19937 rng(7);
  int near_bound = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const bool box = trial % 2 == 1;
    const RobotShape planned = random_shape(rng, box);
    const double size = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 1e-2 : 0.1;
    const RobotShape actual = rigidly_moved(planned, random_rotation(rng, 10.0 * size), random_vector(rng, size));
    const double deviation = shape_deviation(planned, actual);
    const Box obstacle{random_vector(rng, 0.5), random_rotation(rng, M_PI), 0.05 * Eigen::Vector3d::Ones() + random_vector(rng, 0.04).cwiseAbs()};
    const double before = fcl_value(planned, obstacle), after = fcl_value(actual, obstacle);
    if (before <= 0.0 || after <= 0.0) continue;  // FCL's penetration depth is an estimate
    EXPECT_LE(before - after, deviation + 1e-7) << "trial " << trial;
    EXPECT_LE(after - before, deviation + 1e-7) << "trial " << trial;
    if (before - after > 0.5 * deviation) ++near_bound;
  }
  EXPECT_GT(near_bound, 50) << "the bound should be nearly reached when a shape moves toward an obstacle";
}

TEST(ClearanceTube, AShapesDeviationIsItsLargestPointDisplacement) {
  // Against brute force: points sampled through the box (corners included) or along the capsule's segment.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), s01(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const bool box = trial % 2 == 1;
    const RobotShape planned = random_shape(rng, box);
    const Eigen::Matrix3d R = random_rotation(rng, 0.3);
    const Eigen::Vector3d p = random_vector(rng, 0.02);
    const RobotShape actual = rigidly_moved(planned, R, p);
    double brute = 0.0;
    for (int k = 0; k < 4000; ++k) {
      Eigen::Vector3d x;
      if (box) {
        const Box b = planned.box();
        Eigen::Vector3d local(u(rng), u(rng), u(rng));
        if (k < 8) local = Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
        x = b.center + b.rotation * local.cwiseProduct(b.half_extents);
      } else {
        const double s = k == 0 ? 0.0 : k == 1 ? 1.0 : s01(rng);
        x = planned.capsule.a + s * (planned.capsule.b - planned.capsule.a);
      }
      brute = std::max(brute, (R * x + p - x).norm());
    }
    EXPECT_NEAR(shape_deviation(planned, actual), brute, 1e-12) << "trial " << trial;
  }
}

TEST(ClearanceTube, HoldsTheClearancesFclMeasuresAtThePlan) {
  const SimModel& sim = kitchen_sim();
  const RobotModel& robot = sim.robot();
  const SplineTrajectory& traj = kitchen_plan();
  const ClearanceTube tube = clearance_tube(robot, sim.scene(), traj, sim.timestep());
  ASSERT_EQ(static_cast<int>(tube.q.size()), static_cast<int>(std::ceil(traj.duration / sim.timestep() - 1e-9)) + 1);
  for (std::size_t k = 0; k < tube.q.size(); k += 97) {
    JointVector q(robot.dof());
    traj.evaluate(std::min(k * sim.timestep(), traj.duration), q.data(), nullptr, nullptr);
    EXPECT_LT((q - tube.q[k]).cwiseAbs().maxCoeff(), 1e-15);
    const ClearanceReport fcl = clearance(robot, sim.scene(), q.data(), DistanceBackend::kFcl);
    for (std::size_t e = 0; e < robot.external_shapes.size(); ++e)
      EXPECT_NEAR(tube.external[k][e], fcl.external[e].distance, 1e-6) << "step " << k << " shape " << e;
    EXPECT_GT(*std::min_element(tube.external[k].begin(), tube.external[k].end()), 0.0);
  }
}

TEST(ClearanceTube, ARobotInsideItsTubeTouchesNothing) {
  // Executed states scattered around the plan (joint errors up to ~2 cm at the TCP): whenever the tube's
  // bound holds, FCL finds every shape clear of the scene and every enabled self pair apart. Both verdicts
  // must occur, or the test proves nothing.
  const SimModel& sim = kitchen_sim();
  const RobotModel& robot = sim.robot();
  const SplineTrajectory& traj = kitchen_plan();
  const ClearanceTube tube = clearance_tube(robot, sim.scene(), traj, sim.timestep());
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int k = static_cast<int>(rng() % tube.q.size());
    JointVector q = tube.q[k];
    const double scale = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 4e-3 : 1.5e-2;
    for (int i = 0; i < q.size(); ++i) q[i] += scale * noise(rng);
    FrameState fs;
    forward_kinematics(robot, q.data(), fs);
    const TubeWorst w = tube_worst(robot, tube, k, fs);
    if (w.ratio >= 1.0) {
      ++outside;
      continue;
    }
    ++inside;
    const ClearanceReport fcl = clearance(robot, sim.scene(), q.data(), DistanceBackend::kFcl);
    EXPECT_GT(fcl.min_external, 0.0) << "step " << k << ", bound at " << w.ratio << " on " << w.subject;
    EXPECT_GT(fcl.self.distance, 0.0) << "step " << k << ", bound at " << w.ratio << " on " << w.subject;
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
}

TEST(ClearanceTube, TheSelfBoundCountsOnlyTheJointsBetweenThePair) {
  // Moving only the base joint moves every link rigidly together: self distances cannot change, and the
  // self pairs' relative deviation is zero however far the arm swings.
  const SimModel& sim = kitchen_sim();
  const RobotModel& robot = sim.robot();
  ASSERT_FALSE(robot.self_pairs.empty());
  const ClearanceTube tube = clearance_tube(robot, sim.scene(), kitchen_plan(), sim.timestep());
  const int k = static_cast<int>(tube.q.size() / 2);
  JointVector q = tube.q[k];
  FrameState planned_fs, actual_fs;
  forward_kinematics(robot, q.data(), planned_fs);
  q[0] += 0.3;
  forward_kinematics(robot, q.data(), actual_fs);
  ShapeArray actual;
  world_shapes(robot, actual_fs, actual);
  for (const auto& [a, b] : robot.self_pairs) {
    const RobotShape b_back = moved_with_body(actual[b], robot.shapes[a].body, actual_fs, planned_fs);
    ShapeArray planned;
    world_shapes(robot, planned_fs, planned);
    EXPECT_LT(shape_deviation(planned[b], b_back), 1e-12) << robot.shapes[a].name << "/" << robot.shapes[b].name;
  }
}

TEST(ClearanceTube, ThePlantStudysRulesJudgeWhatTheyName) {
  // An unmodelled 1 kg under the default 10 Hz loop sags the TCP past the fixed 1 mm bound: the tcp rule
  // fails the run there, the clearance rule measures the same error without judging it and passes or fails
  // on the plan's clearance alone.
  const SimModel& sim = kitchen_sim();
  const SplineTrajectory& traj = kitchen_plan();
  const PlantSample plant = payload_plant(sim.dof(), 1.0);
  PlantStudyOptions tcp, tube;
  tcp.tracking = TrackingRule::kTcpBound;
  const PlantRun a = run_on_plant(sim, traj, plant, tcp);
  const PlantRun b = run_on_plant(sim, traj, plant, tube);
  ASSERT_FALSE(a.passed);
  EXPECT_EQ(a.first.check, check::kTcpTracking);
  EXPECT_NE(b.first.check, check::kTcpTracking);
  EXPECT_GT(b.max_tcp_tracking_error_m, 1e-3);
  EXPECT_GT(b.max_tracking_clearance_ratio, 0.0);
  EXPECT_EQ(b.passed || b.first.check != check::kTrackingClearance, b.max_tracking_clearance_ratio < 1.0);
}

TEST(ClearanceTube, ARunThatWouldTouchBreaksItsTubeFirst) {
  // The clearance rule runs without MuJoCo's contacts (plant_study.cpp says why), which is sound only if no
  // run reaches a contact before it breaks the tube. A 1 Hz loop under an unmodelled 4 kg lets the arm sag
  // into the kitchen: with contacts simulated (the tcp rule, its bound too wide to stop the run) it touches
  // something; under the clearance rule the run fails on tracking_clearance no later than that.
  const SimModel& sim = kitchen_sim();
  SplineTrajectory traj = kitchen_plan();
  traj.duration = 4.0;  // the same path, slow enough that no speed limit stops the run first
  const PlantSample plant = payload_plant(sim.dof(), 4.0);
  PlantStudyOptions touching, tube;
  touching.tracking = TrackingRule::kTcpBound;
  touching.verify.max_tcp_tracking_error = 10.0;
  for (PlantStudyOptions* o : {&touching, &tube}) o->execution.bandwidth = 2.0 * M_PI * 1.0;
  ASSERT_TRUE(contacts_simulated(touching.tracking));
  ASSERT_FALSE(contacts_simulated(tube.tracking));
  const PlantRun a = run_on_plant(sim, traj, plant, touching);
  const PlantRun b = run_on_plant(sim, traj, plant, tube);
  ASSERT_FALSE(a.passed);
  ASSERT_TRUE(a.first.check == check::kCollision || a.first.check == check::kSelfCollision)
      << a.first.check << " " << a.first.subject << " at " << a.first.first_time << " s";
  ASSERT_FALSE(b.passed);
  EXPECT_EQ(b.first.check, check::kTrackingClearance);
  EXPECT_LE(b.first.first_time, a.first.first_time) << a.first.subject;
  EXPECT_TRUE(std::isnan(b.min_contact_distance_m));
}

TEST(ClearanceTube, ThePositionServosDelayIsItsCommandsLateness) {
  // The drive reads its own encoder at once; the targets arrive late. So with a delay the reference the loop
  // follows is the undelayed one shifted by the delay, and plan_time_s says so.
  const SimModel& sim = kitchen_sim();
  SplineTrajectory traj = kitchen_plan();
  traj.duration *= 1.5;
  std::vector<JointVector> late, prompt;
  std::vector<double> late_t, prompt_t;
  for (int delay : {0, 3}) {
    ExecutionOptions e;
    e.controller = ControllerKind::kPosition;
    e.delay_steps = delay;
    auto& q = delay ? late : prompt;
    auto& t = delay ? late_t : prompt_t;
    execute(sim, traj, e, [&](const mjData&, const StepRecord& r) {
      q.push_back(r.q_des);
      t.push_back(r.plan_time_s);
    });
  }
  ASSERT_EQ(late.size(), prompt.size());
  for (std::size_t k = 3; k + 3 < late.size(); k += 17) {
    EXPECT_LT((late[k] - prompt[k - 3]).cwiseAbs().maxCoeff(), 1e-12) << "step " << k;
    if (prompt_t[k - 3] > 0.0 && late_t[k] < traj.duration) {
      EXPECT_NEAR(late_t[k], prompt_t[k - 3], 1e-9);
    }
  }
}

}  // namespace
}  // namespace knotspan
