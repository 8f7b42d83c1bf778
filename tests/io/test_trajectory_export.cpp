// Exports for execution (ROS 2 JointTrajectory YAML, URScript servoj programs) read back by the readers
// verify --csv uses: the samples read back are the spline's states at the stream's instants, joints are
// matched by name, and malformed files are refused naming the field or line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "planner/io/command_times.hpp"
#include "planner/io/foreign_trajectory.hpp"
#include "planner/io/ros_joint_trajectory.hpp"
#include "planner/io/urscript_servoj.hpp"
#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"
#include "support/input_error_message.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

using test::message_of;

const std::vector<std::string> kJoints = {"a", "b", "c", "d", "e", "f"};

// A quintic spline with random control points: nothing about it is special to the writers.
SplineTrajectory random_spline(int dof, double duration_s, unsigned seed) {
  SplineTrajectory s;
  s.basis = BSplineBasis(5, 12);
  s.duration = duration_s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  s.control.resize(12, dof);
  for (int i = 0; i < s.control.size(); ++i) s.control.data()[i] = u(rng);
  return s;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_dir("export") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(CommandTimes, StepOnePeriodFromZeroAndEndOnTheDuration) {
  for (const auto& [T, rate] : {std::pair{1.0, 100.0}, {1.0137, 500.0}, {0.0004, 1000.0}}) {
    const std::vector<double> t = command_times(T, rate);
    ASSERT_GE(t.size(), 2u);
    EXPECT_EQ(t.front(), 0.0);
    EXPECT_EQ(t.back(), T);
    for (std::size_t k = 1; k < t.size(); ++k) {
      EXPECT_GT(t[k], t[k - 1]);
      EXPECT_LE(t[k] - t[k - 1], 1.0 / rate + 1e-15);
      if (k + 1 < t.size()) {
        EXPECT_NEAR(t[k] - t[k - 1], 1.0 / rate, 1e-12);
      }
    }
  }
}

TEST(RosJointTrajectory, ReadsBackTheSplinesStatesAtEveryPointToTheLastDigit) {
  const SplineTrajectory s = random_spline(6, 1.2345, 1);
  const std::string path = write("ros.yaml", ros_joint_trajectory_text(s, kJoints, 100.0, "a test"));
  const SampledTrajectory r = read_ros_joint_trajectory(path, kJoints);
  const std::vector<double> times = command_times(s.duration_s(), 100.0);
  ASSERT_EQ(r.samples(), static_cast<int>(times.size()));
  EXPECT_TRUE(r.velocities_given());
  EXPECT_TRUE(r.accelerations_given());
  EXPECT_NEAR(r.duration_s(), s.duration_s(), 1e-9);  // time_from_start is in whole nanoseconds
  double q[6], qd[6], qdd[6], rq[6], rqd[6], rqdd[6];
  for (double t : times) {
    s.evaluate(t, q, qd, qdd);
    r.evaluate(t, rq, rqd, rqdd);  // at a sample the interpolation returns the sample
    for (int j = 0; j < 6; ++j) {
      // A point's time is rounded to 0.5 ns; the spline moves < 1e-8 rad in it at these speeds.
      EXPECT_NEAR(rq[j], q[j], 1e-7) << "t " << t << " joint " << j;
      EXPECT_NEAR(rqd[j], qd[j], 1e-6 * (1 + std::abs(qd[j])));
      EXPECT_NEAR(rqdd[j], qdd[j], 1e-5 * (1 + std::abs(qdd[j])));
    }
  }
}

TEST(RosJointTrajectory, MatchesJointsByNameInAnyOrder) {
  const SplineTrajectory s = random_spline(6, 1.0, 2);
  const std::string path = write("ros_order.yaml", ros_joint_trajectory_text(s, kJoints, 50.0, ""));
  const std::vector<std::string> reversed(kJoints.rbegin(), kJoints.rend());
  const SampledTrajectory r = read_ros_joint_trajectory(path, reversed);
  double q[6], rq[6];
  s.evaluate(0.5, q, nullptr, nullptr);
  r.evaluate(0.5, rq, nullptr, nullptr);
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(rq[5 - j], q[j], 1e-9);
}

TEST(RosJointTrajectory, RefusesMessagesThatDoNotDescribeOneMotionOfTheseJoints) {
  const SplineTrajectory s = random_spline(6, 1.0, 3);
  const std::string good = ros_joint_trajectory_text(s, kJoints, 10.0, "");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(good, "- f\n", "- a\n"), "joint_names[5]: 'a' is named twice"},
      {replaced(good, "- f\n", "- g\n"), "joint_names[5]: 'g' is not a joint of the robot"},
      {replaced(good, "  effort: []\n  time_from_start:\n    sec: 0\n    nanosec: 100000000",
                "  effort: []\n  time_from_start:\n    sec: 0\n    nanosec: 0"),
       "points[1].time_from_start: time 0 s does not increase"},
      {replaced(good, "    nanosec: 100000000", "    nanosec: 1000000000"),
       "points[1].time_from_start.nanosec: must be in [0, 1e9)"},
      {replaced(good, "joint_names:", "joint_name:"), "joint_name: unknown key 'joint_name' (did you mean"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string m = message_of([&] { read_ros_joint_trajectory(write("bad.yaml", text), kJoints); });
    EXPECT_NE(m.find(expected), std::string::npos) << m;
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
  }
  // Velocities in every point or in none.
  std::string some = good;
  const auto first = some.find("  velocities:\n");
  const auto end = some.find("  accelerations:", first);
  some.replace(first, end - first, "  velocities: []\n");
  const std::string m = message_of([&] { read_ros_joint_trajectory(write("some.yaml", some), kJoints); });
  EXPECT_NE(m.find("velocities are given in some points but not in this one"), std::string::npos) << m;
}

TEST(UrScriptServoj, TargetsAreTheSplinesPositionsOnePeriodApartAndHoldTheGoal) {
  const SplineTrajectory s = random_spline(6, 1.0137, 4);
  ServojOptions o;
  const std::string path = write("motion.script", urscript_servoj_text(s, kJoints, o, "a test"));
  const SampledTrajectory r = read_foreign_trajectory(path, kJoints);
  EXPECT_EQ(foreign_format_of(path), ForeignFormat::kUrScript);
  const long targets = static_cast<long>(std::ceil(s.duration_s() * o.rate_hz));
  ASSERT_EQ(r.samples(), targets + 1);  // the movej's start and the servoj targets
  EXPECT_FALSE(r.velocities_given());
  EXPECT_NEAR(r.duration_s(), targets / o.rate_hz, 1e-12);
  double q[6], rq[6];
  for (long k = 0; k <= targets; ++k) {
    const double t = k / o.rate_hz;
    s.evaluate(std::min(t, s.duration_s()), q, nullptr, nullptr);
    r.evaluate(t, rq, nullptr, nullptr);
    // Exact but for the reader's sum of the periods (its times are off by ~1e-16 s).
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(rq[j], q[j], 1e-12) << k;
  }
}

TEST(UrScriptServoj, RefusesOtherJointsOtherStatementsAndOtherArms) {
  const SplineTrajectory s = random_spline(6, 0.1, 5);
  const std::string good = urscript_servoj_text(s, kJoints, ServojOptions{}, "t");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(good, "# joints: a, b, c, d, e, f", "# joints: b, a, c, d, e, f"),
       "line 2: the program's joints (b, a, c, d, e, f) are not the robot's, in its order"},
      {replaced(good, "  stopj(2.0)\n", "  set_digital_out(0, True)\n"), "not a movej([...], ...) or servoj"},
      {replaced(good, ", 0, 0, 0.002, 0.1, 300)", ", 0, 0, 0, 0.1, 300)"), "t > 0"},
      {replaced(good, "knotspan_motion()\n", ""), "the program is not complete"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string m = message_of([&] { read_urscript_servoj(write("bad.script", text), kJoints); });
    EXPECT_NE(m.find(expected), std::string::npos) << m;
  }
  const std::string seven = message_of([&] {
    urscript_servoj_text(random_spline(7, 1.0, 6), {"a", "b", "c", "d", "e", "f", "g"}, {}, "t");
  });
  EXPECT_NE(seven.find("6 joints; this trajectory has 7"), std::string::npos) << seven;
  ServojOptions slow;
  slow.gain = 50.0;
  EXPECT_NE(message_of([&] { check_servoj_options(slow, "--"); }).find("--gain: must be in [100, 2000]"),
            std::string::npos);
}

}  // namespace
}  // namespace knotspan
