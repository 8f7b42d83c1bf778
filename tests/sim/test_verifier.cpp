// Executing plans in MuJoCo and verifying them: a feasible plan passes cleanly; a too-fast plan, a plan
// through the kitchen, and a plan whose violation hides between the planner's samples are each caught and
// attributed to the right joint, shapes and time.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "planner/robot/dynamics.hpp"
#include "sim/report_writers.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

namespace fs = std::filesystem;

const SimModel& kitchen_sim() {
  static const SimModel s = SimModel::build(test::kitchen().world);
  return s;
}

SplineTrajectory slow_plan() {
  return test::line_spline(test::state_q("start0"), test::state_q("goal4"), 10.0);
}

const Violation* earliest(const VerifyReport& r, const std::string& check) {
  for (const Violation& v : r.violations)
    if (v.check == check) return &v;  // violations are ordered by first_time
  return nullptr;
}

TEST(Verifier, SlowCollisionFreePlanTracksWithinAMillimetreAndPasses) {
  const SplineTrajectory plan = slow_plan();
  ASSERT_GT(test::path_clearance(test::kitchen().robot, test::kitchen().scene, plan, 1000).min, 0.01);
  const std::string out = test::temp_dir("verify_slow");
  const VerifyReport r = execute_and_verify(kitchen_sim(), plan, out);
  for (const Violation& v : r.violations)
    ADD_FAILURE() << v.check << " " << v.subject << " at " << v.first_time;
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(r.execution.goal_reached);
  EXPECT_EQ(r.contact_steps, 0);
  EXPECT_LT(r.max_tcp_tracking_error, 1e-3);
  EXPECT_GT(r.max_tcp_tracking_error, 0.0);
  EXPECT_GT(r.max_tcp_speed, 0.1);  // the TCP really moved
  EXPECT_LE(r.max_tcp_speed, r.tcp_speed_limit);
  for (const JointSummary& j : r.joints) {
    EXPECT_EQ(j.saturated_steps, 0) << j.joint;
    EXPECT_LT(j.max_torque_cmd, j.effort_limit) << j.joint;
    EXPECT_LT(j.max_torque_model_error, 1.0) << j.joint;
  }
  const int steps = static_cast<int>(std::lround((plan.duration + 0.5) / kitchen_sim().timestep()));
  EXPECT_EQ(r.execution.steps, steps);

  // The files the plan-and-verify command ships.
  for (const char* f : {"model.xml", "verify.json", "verify.csv", "verify.png", "report.html"})
    EXPECT_GT(fs::exists(out + "/" + f) ? fs::file_size(out + "/" + f) : 0, 100u) << f;
  std::ifstream json_in(out + "/verify.json");
  const nlohmann::json j = nlohmann::json::parse(json_in);
  EXPECT_TRUE(j["passed"].get<bool>());
  EXPECT_EQ(j["joints"].size(), 6u);
  EXPECT_NEAR(j["tcp"]["max_tracking_error"].get<double>(), r.max_tcp_tracking_error, 1e-12);
  std::ifstream csv(out + "/verify.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find("wrist_3_joint_tau_applied"), std::string::npos);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, steps);
  std::ifstream png(out + "/verify.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  fs::remove_all(out);
}

TEST(Verifier, PlannerDynamicsThatAreNotTheRobotsAreFlaggedAsATorqueModelError) {
  // The sim's bodies come from the URDF; the planner model (feed-forward) gets a 3x heavier upper arm, so
  // the PD feedback has to carry its missing gravity load on the shoulder.
  RobotModel wrong = test::kitchen().robot;
  wrong.bodies[1].mass *= 3.0;
  const SimModel sim = SimModel::build(World(wrong, test::kitchen().scene));
  const VerifyReport r = verify(sim, slow_plan());
  const Violation* v = r.find(check::kTorqueModel, "shoulder_lift_joint");
  ASSERT_NE(v, nullptr) << "max |tau_sim - tau_plan| " << r.max_torque_model_error;
  EXPECT_GT(v->worst_value, VerifyOptions{}.max_torque_model_error);
  EXPECT_DOUBLE_EQ(v->limit, VerifyOptions{}.max_torque_model_error);
  EXPECT_DOUBLE_EQ(r.torque_model_error_bound, VerifyOptions{}.max_torque_model_error);
  // The true model stays well inside the same bound on the same plan.
  const VerifyReport ok = verify(kitchen_sim(), slow_plan());
  EXPECT_EQ(ok.find(check::kTorqueModel), nullptr);
  EXPECT_LT(ok.max_torque_model_error, 0.2 * VerifyOptions{}.max_torque_model_error);
}

TEST(Verifier, TenTimesFasterPlanIsFlaggedOnTheJointThePlannerDynamicsPredict) {
  SplineTrajectory plan = slow_plan();
  plan.duration *= 0.1;
  // Where the planner's own dynamics say the first torque limit is crossed (at the physics step rate).
  const RobotModel& robot = kitchen_sim().robot();
  int first_joint = -1, worst_joint = -1;
  double first_time = 0.0, worst_ratio = 0.0;
  JointVector q(6), qd(6), qdd(6), tau(6);
  for (double t = 0.0; t <= plan.duration; t += kitchen_sim().timestep()) {
    plan.evaluate(t, q.data(), qd.data(), qdd.data());
    rnea(robot, q.data(), qd.data(), qdd.data(), tau.data());
    for (int i = 0; i < 6; ++i) {
      const double ratio = std::abs(tau[i]) / robot.bodies[i].limits.effort;
      if (ratio > 1.0 && first_joint < 0) first_joint = i, first_time = t;
      if (ratio > worst_ratio) worst_ratio = ratio, worst_joint = i;
    }
  }
  ASSERT_GE(first_joint, 0);
  const VerifyReport r = verify(kitchen_sim(), plan);
  EXPECT_FALSE(r.passed);
  const Violation* torque = earliest(r, check::kTorque);
  ASSERT_NE(torque, nullptr);
  EXPECT_EQ(torque->subject, robot.bodies[first_joint].joint_name);
  EXPECT_NEAR(torque->first_time, first_time, 3e-3);
  EXPECT_GT(torque->ratio, 1.0);
  EXPECT_EQ(torque->limit, robot.bodies[first_joint].limits.effort);
  const Violation* worst = r.find(check::kTorque, robot.bodies[worst_joint].joint_name);
  ASSERT_NE(worst, nullptr);
  EXPECT_GT(worst->ratio, 0.5 * worst_ratio);  // saturation only bounds what the sim can reproduce
  EXPECT_GT(r.joints[first_joint].saturated_steps, 0);
  EXPECT_NE(r.find(check::kVelocity), nullptr);
  EXPECT_NE(r.find(check::kTcpSpeed, "tcp"), nullptr);
}

TEST(Verifier, StraightLineThroughTheKitchenIsFlaggedWithTheShapesThatCollide) {
  const RobotModel& robot = kitchen_sim().robot();
  const Scene& scene = kitchen_sim().scene();
  const SplineTrajectory plan = test::line_spline(test::state_q("start0"), test::state_q("goal1"), 10.0);
  JointVector q(6);
  plan.evaluate(0.5 * plan.duration, q.data(), nullptr, nullptr);
  ASSERT_LT(test::path_clearance(robot, scene, plan, 110).min, 0.0);
  // The planner's geometry: first instant (at the physics step) where a shape enters an obstacle.
  std::string expected;
  double expected_time = -1.0;
  for (double t = 0.0; t <= plan.duration && expected_time < 0; t += kitchen_sim().timestep()) {
    plan.evaluate(t, q.data(), nullptr, nullptr);
    const ClearanceReport c = clearance(robot, scene, q.data());
    if (c.min_external < 0.0) {
      const int shape = robot.external_shapes[c.min_external_index];
      expected = "robot/" + robot.shapes[shape].name + " vs scene/" +
                 scene.obstacles[c.external[c.min_external_index].obstacle].name;
      expected_time = t;
    }
  }
  ASSERT_GE(expected_time, 0.0);
  const VerifyReport r = verify(kitchen_sim(), plan);
  EXPECT_FALSE(r.passed);
  const Violation* hit = earliest(r, check::kCollision);
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->subject, expected);
  EXPECT_NEAR(hit->first_time, expected_time, 5e-3);
  EXPECT_GT(hit->worst_value, 0.0);
  EXPECT_GT(r.max_penetration, 0.0);
  EXPECT_GT(r.contact_steps, 0);
  // Until the first contact the plan was tracked: the collision is the plan's, not the controller's.
  for (const Violation& v : r.violations)
    EXPECT_GE(v.first_time, expected_time - 5e-3) << v.check << v.subject;
}

TEST(Verifier, TwoMillisecondStepStillTracksWithinAMillimetre) {
  SimOptions options;
  options.timestep_s = 2e-3;
  const SimModel sim = SimModel::build(test::kitchen().world, options);
  const VerifyReport r = verify(sim, slow_plan());
  EXPECT_TRUE(r.passed);
  EXPECT_LT(r.max_tcp_tracking_error, 1e-3);
  EXPECT_EQ(r.execution.steps, static_cast<int>(std::lround(10.5 / 2e-3)));
}

TEST(Verifier, SelfCollisionIsReportedForAnSrdfPairOnly) {
  // Free space (no obstacles): any contact is a self contact and must come from an enabled pair.
  const RobotModel& robot = kitchen_sim().robot();
  Scene empty;
  empty.base_pose = robot.base_pose;
  std::mt19937 rng(7);
  JointVector q(6);
  SelfDistance self;
  for (int trial = 0; trial < 100000 && !(self.distance < -0.01); ++trial) {
    for (int i = 0; i < 6; ++i) q[i] = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    self = clearance(robot, empty, q.data()).self;
  }
  ASSERT_LT(self.distance, -0.01);
  const auto [a, b] = robot.self_pairs[self.pair];
  const SimModel sim = SimModel::build(World(robot, empty));
  ExecutionOptions hold;
  hold.settle_time = 0.0;
  const VerifyReport r = verify(sim, test::line_spline(q, q, 0.05), hold);
  const Violation* hit = earliest(r, check::kSelfCollision);
  ASSERT_NE(hit, nullptr);
  EXPECT_EQ(hit->first_time, 0.0);
  EXPECT_NE(
      r.find(check::kSelfCollision, "robot/" + robot.shapes[a].name + " vs robot/" + robot.shapes[b].name),
      nullptr);
  EXPECT_EQ(r.find(check::kCollision), nullptr);
  for (const Violation& v : r.violations) {
    if (v.check != check::kSelfCollision) continue;
    bool enabled = false;
    for (const auto& [i, j] : robot.self_pairs)
      enabled |= v.subject == "robot/" + robot.shapes[i].name + " vs robot/" + robot.shapes[j].name;
    EXPECT_TRUE(enabled) << v.subject;
  }
}

// verify.png, the static picture: every family, the verdict and the first violation, each violation shaded in
// the panel of its family (checked on gnuplot's script: the pixels are gnuplot's business).
TEST(Verifier, ThePlotShowsEveryFamilyTheVerdictAndEachViolationInItsPanel) {
  SplineTrajectory plan = slow_plan();
  plan.duration *= 0.1;
  const VerifyReport r = verify(kitchen_sim(), plan);
  ASSERT_FALSE(r.passed);
  const std::string script = verify_plot_script(r, VerifyOptions{}, "set output 'x.png'\n");
  const Violation& first = r.violations.front();
  EXPECT_NE(script.find("title 'FAILED in MuJoCo: " + std::to_string(r.violations.size()) +
                        " violated check(s); first: " + first.check + " " + first.subject + " at t = "),
            std::string::npos);
  // One panel per family, in this order.
  const std::vector<std::string> titles = {"joint position", "joint velocity", "joint acceleration",
                                           "commanded torque", "applied torque", "TCP speed", "min contact distance",
                                           "joint tracking error", "TCP tracking error", "|applied - planned torque|"};
  std::vector<std::string> panels;  // the text of each panel, from its title to the next
  for (std::size_t at = script.find("set title '"); at != std::string::npos;) {
    const std::size_t next = script.find("set title '", at + 1);
    panels.push_back(script.substr(at, next == std::string::npos ? std::string::npos : next - at));
    at = next;
  }
  ASSERT_EQ(panels.size(), titles.size());
  for (std::size_t p = 0; p < titles.size(); ++p) EXPECT_EQ(panels[p].find("set title '" + titles[p]), 0u) << p;
  // Each violated check is shaded once in its family's panel (of the position ... speed panels; the ratio
  // families here), and the number of shaded spans is the number of violations of the panel's checks.
  const std::vector<std::string> checks = {check::kPosition, check::kVelocity, check::kAcceleration,
                                           check::kTorque, check::kAppliedTorque, check::kTcpSpeed};
  for (std::size_t p = 0; p < checks.size(); ++p) {
    int expected = 0;
    for (const Violation& v : r.violations) expected += v.check == checks[p];
    int shaded = 0;
    for (std::size_t at = 0; (at = panels[p].find(" rect from ", at)) != std::string::npos; ++at) ++shaded;
    EXPECT_EQ(shaded, expected) << titles[p];
  }
  EXPECT_NE(panels[1].find(" rect from "), std::string::npos) << "the velocity violations";
  // A passed run: its verdict, nothing shaded.
  const VerifyReport ok = verify(kitchen_sim(), slow_plan());
  ASSERT_TRUE(ok.passed);
  const std::string clean = verify_plot_script(ok, VerifyOptions{}, "");
  EXPECT_NE(clean.find("title 'PASSED in MuJoCo"), std::string::npos);
  EXPECT_EQ(clean.find(" rect from "), std::string::npos);
}

TEST(Verifier, PlotWriterNamesGnuplotWhenItIsMissing) {
  const VerifyReport r =
      verify(kitchen_sim(), test::line_spline(test::state_q("start0"), test::state_q("start0"), 0.1));
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  const std::string dir = test::temp_dir("plot");
  try {
    write_verify_plot(r, VerifyOptions{}, dir + "/verify.png");
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace knotspan
