// The command stream (command_stream.hpp) and its checks in the verifier: the backward differences of the
// plan sampled at 1 kHz are the spline's velocity, acceleration and jerk (half, one and one and a half ticks
// back), a rest-to-rest plan is framed by held ticks, and the command_* checks name the joint whose limit the
// stream breaks, judging jerk only for a robot with jerk limits; the simulated jerk (joint_jerk) against
// twice the jerk limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include "sim/command_stream.hpp"
#include "sim/report_writers.hpp"
#include "sim/run_page.hpp"
#include "sim/verifier.hpp"
#include "sim_fixture.hpp"

namespace knotspan {
namespace {

SplineTrajectory plan(double duration) {
  return test::line_spline(test::state_q("start0"), test::state_q("goal4"), duration);
}

TEST(CommandStream, DifferencesAreTheSplinesDerivativesAtTheirMidpoints) {
  const SplineTrajectory s = plan(2.0);
  const double dt = 1e-3;
  std::array<double, 4> worst{}, scale{};
  std::array<int, 4> count{};
  std::array<double, 4> first_time{1e9, 1e9, 1e9, 1e9};
  for_each_command_difference(s, 1000.0, [&](const CommandDifference& c) {
    ++count[c.order];
    first_time[c.order] = std::min(first_time[c.order], c.t);
    // The k-th backward difference at tick t is the k-th derivative at t - k dt / 2 (+ O(dt^2)).
    const double at = std::clamp(c.t - 0.5 * c.order * dt, 0.0, s.duration);
    std::array<double, kMaxJoints> q{}, qd{}, qdd{}, jerk{};
    s.evaluate(at, q.data(), qd.data(), qdd.data());
    s.evaluate_jerk(at, jerk.data());
    const double* want = c.order == 1 ? qd.data() : c.order == 2 ? qdd.data() : jerk.data();
    // Where a held tick enters the difference, the spline's derivative is not the reference: the ends of a
    // rest-to-rest line have zero velocity and acceleration but not zero jerk.
    if (c.t - c.order * dt < 0.0 || c.t > s.duration) return;
    for (int j = 0; j < s.dof(); ++j) {
      worst[c.order] = std::max(worst[c.order], std::abs(c.value[j] - want[j]));
      scale[c.order] = std::max(scale[c.order], std::abs(want[j]));
    }
  });
  // Ticks -3 .. 2003 (three held before, 2000 moving, three held after): one difference fewer per order.
  EXPECT_EQ(count[1], 2006);
  EXPECT_EQ(count[2], 2005);
  EXPECT_EQ(count[3], 2004);
  EXPECT_NEAR(first_time[1], -2e-3, 1e-12);
  EXPECT_NEAR(first_time[3], 0.0, 1e-12);
  for (int order = 1; order <= 3; ++order) {
    EXPECT_GT(scale[order], 0.1) << order;
    // Central differences about the midpoint: dt^2 |q^(order+2)| / 24, measured at ~1e-6 of the scale.
    EXPECT_LT(worst[order], 1e-4 * scale[order]) << "order " << order;
  }
}

TEST(CommandStream, AStartThatMovesIsDifferencedFromItsFirstTick) {
  SplineTrajectory s = plan(2.0);
  s.control.row(1) = s.control.row(0) + 0.01 * Eigen::RowVectorXd::Ones(s.dof());  // qd(0) != 0
  double first = 1e9;
  for_each_command_difference(s, 1000.0, [&](const CommandDifference& c) { first = std::min(first, c.t); });
  EXPECT_NEAR(first, 1e-3, 1e-12);
}

const SimModel& jerk_limited_sim(double jerk) {
  static std::map<double, std::unique_ptr<SimModel>> models;
  auto& m = models[jerk];
  if (!m) {
    RobotModel robot = test::kitchen().robot;
    for (Body& b : robot.bodies) b.limits.jerk = jerk;
    m = std::make_unique<SimModel>(SimModel::build(World(std::move(robot), test::kitchen().scene)));
  }
  return *m;
}

TEST(CommandStream, VerifierJudgesTheStreamsJerkOnlyAgainstJerkLimits) {
  const SplineTrajectory s = plan(10.0);  // slow and clear of the kitchen: passes every other check
  double peak = 0.0;
  for_each_command_difference(s, 1000.0, [&](const CommandDifference& c) {
    if (c.order == 3) peak = std::max(peak, c.value.cwiseAbs().maxCoeff());
  });
  ASSERT_GT(peak, 0.0);
  VerifyOptions o;
  o.keep_series = false;
  const VerifyReport none = verify(SimModel::build(test::kitchen().world), s, {}, o);
  EXPECT_TRUE(none.passed);
  EXPECT_EQ(none.find(check::kCommandJerk), nullptr);
  double reported = 0.0;
  for (const JointSummary& j : none.joints) reported = std::max(reported, j.max_command_jerk);
  EXPECT_EQ(reported, peak);  // reported even without a limit
  EXPECT_EQ(none.command_rate_hz, 1000.0);

  const VerifyReport above = verify(jerk_limited_sim(2.0 * peak), s, {}, o);
  EXPECT_TRUE(above.passed);
  const VerifyReport below = verify(jerk_limited_sim(0.5 * peak), s, {}, o);
  EXPECT_FALSE(below.passed);
  ASSERT_NE(below.find(check::kCommandJerk), nullptr);
  double worst = 0.0;
  for (const Violation& w : below.violations) {
    if (w.check == check::kJerk) continue;  // the simulated jerk may pass twice half the peak too
    EXPECT_EQ(w.check, check::kCommandJerk) << w.subject;  // nothing else fails
    EXPECT_GT(w.ratio, 1.0);
    EXPECT_EQ(w.limit, 0.5 * peak);
    worst = std::max(worst, w.ratio);
  }
  EXPECT_NEAR(worst, 2.0, 1e-12);  // the peak joint's jerk over half the peak
  double simulated = 0.0;
  for (const JointSummary& j : below.joints) simulated = std::max(simulated, j.max_jerk);
  // The simulated motion follows the plan's jerk (qacc differenced per step), feedback riding on it.
  EXPECT_GT(simulated, 0.8 * peak);
  EXPECT_LT(simulated, 1.5 * peak);
  // Judged against simulated_jerk_factor (2) x the limit: a limit of a quarter of the peak breaks it.
  const VerifyReport quarter = verify(jerk_limited_sim(0.25 * peak), s, {}, o);
  const Violation* sim = quarter.find(check::kJerk);
  ASSERT_NE(sim, nullptr);
  EXPECT_EQ(sim->limit, 2.0 * 0.25 * peak);
}

TEST(CommandStream, VerifierJudgesThePlannedTorqueRateOnlyAgainstTorqueRateLimits) {
  const SplineTrajectory s = plan(10.0);
  VerifyOptions o;
  o.keep_series = false;
  const VerifyReport none = verify(SimModel::build(test::kitchen().world), s, {}, o);
  double peak = 0.0;
  for (const JointSummary& j : none.joints) peak = std::max(peak, j.max_torque_rate);
  ASSERT_GT(peak, 0.0);  // reported even without a limit
  EXPECT_EQ(none.find(check::kTorqueRate), nullptr);
  RobotModel robot = test::kitchen().robot;
  for (Body& b : robot.bodies) b.limits.torque_rate = 0.5 * peak;
  const VerifyReport below = verify(SimModel::build(World(std::move(robot), test::kitchen().scene)), s, {}, o);
  double worst = 0.0;
  for (const Violation& v : below.violations) {
    EXPECT_EQ(v.check, check::kTorqueRate) << v.subject;
    worst = std::max(worst, v.ratio);
  }
  EXPECT_NEAR(worst, 2.0, 1e-9);
}

TEST(CommandStream, VerifierJudgesTheStreamsAccelerationAtTheControllerRate) {
  // Twice too fast for the acceleration limits: the stream breaks them as the physics does.
  const SplineTrajectory s = plan(0.25);
  VerifyOptions o;
  o.keep_series = false;
  const VerifyReport r = verify(SimModel::build(test::kitchen().world), s, {}, o);
  const Violation* a = r.find(check::kCommandAcceleration);
  ASSERT_NE(a, nullptr);
  EXPECT_GT(a->ratio, 1.0);
  const Violation* sim = r.find(check::kAcceleration, a->subject);
  EXPECT_NE(sim, nullptr) << "the simulated acceleration of " << a->subject << " breaks its limit too";
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

// The report page and verify.png show jerk and torque rate as families of their own exactly when the robot
// has such limits, judged as the verifier judges them.
TEST(CommandStream, ThePageAndThePlotShowJerkAndTorqueRateWhereTheRobotLimitsThem) {
  const SplineTrajectory s = plan(10.0);
  const char* jerk_title = "simulated joint jerk / (jerk limit x simulated_jerk_factor)";
  const char* rate_title = "feed-forward torque rate / limit";
  const SimModel plain = SimModel::build(test::kitchen().world);
  const VerifyReport none = verify(plain, s, {}, VerifyOptions{});
  const std::string plain_page = run_page_text(plain, none, VerifyOptions{}, RunFacts{});
  EXPECT_EQ(plain_page.find(jerk_title), std::string::npos);
  EXPECT_EQ(plain_page.find(rate_title), std::string::npos);
  EXPECT_EQ(verify_plot_script(none, VerifyOptions{}, "").find("simulated jerk"), std::string::npos);

  double peak = 0.0;
  for (const JointSummary& j : none.joints) peak = std::max(peak, j.max_jerk);
  RobotModel robot = test::kitchen().robot;
  for (Body& b : robot.bodies) {
    b.limits.jerk = 0.25 * peak;  // the simulated jerk breaks 2 x this
    b.limits.torque_rate = 1e6;
  }
  const SimModel limited = SimModel::build(World(std::move(robot), test::kitchen().scene));
  const VerifyReport r = verify(limited, s, {}, VerifyOptions{});
  ASSERT_NE(r.find(check::kJerk), nullptr);
  ASSERT_FALSE(r.series.empty());
  double series_peak = 0.0;
  for (const VerifySample& v : r.series) series_peak = std::max(series_peak, v.jerk.cwiseAbs().maxCoeff());
  double summary_peak = 0.0;
  for (const JointSummary& j : r.joints) summary_peak = std::max(summary_peak, j.max_jerk);
  EXPECT_EQ(series_peak, summary_peak);  // the series holds what the check judged
  const std::string page = run_page_text(limited, r, VerifyOptions{}, RunFacts{});
  EXPECT_NE(page.find(jerk_title), std::string::npos);
  EXPECT_NE(page.find(rate_title), std::string::npos);
  const std::string script = verify_plot_script(r, VerifyOptions{}, "");
  EXPECT_NE(script.find("simulated jerk / (jerk limit x 2)"), std::string::npos);
  EXPECT_NE(script.find("feed-forward torque rate / limit"), std::string::npos);
  EXPECT_NE(script.find("layout 6,2"), std::string::npos);  // 12 panels
}

}  // namespace
}  // namespace knotspan
