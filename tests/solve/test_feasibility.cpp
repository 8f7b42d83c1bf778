// The plan verdict (feasibility.hpp) against a direct re-computation: every planning sample and every point
// of the 10x re-sampling evaluated on its own (SplineTrajectory::evaluate, no broad phase, no shared basis
// tables, no evaluation shared between the two passes). The numbers must agree exactly: the verdict's
// shortcuts compute the same values.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "planner/solve/feasibility.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

struct Reference {
  std::map<std::string, double> family_worst;
  double max_violation = -std::numeric_limits<double>::infinity();
  double min_clearance_m = std::numeric_limits<double>::infinity();
  bool success = true;
  double worst_score = -std::numeric_limits<double>::infinity();
  double worst_time = 0.0, worst_value = 0.0;
  int worst_row = -1;
};

void sample(const TrajectoryProblem& problem, const SplineTrajectory& traj, double u, Reference& ref) {
  const SampleContext& ctx = problem.context();
  const RowLayout& L = ctx.layout;
  const LimitSet& lim = problem.true_limits();
  const double t = u * traj.duration;
  SampleState s;
  traj.evaluate(t, s.q.data(), s.qd.data(), s.qdd.data());
  if (L.needs_jerk()) traj.evaluate_jerk(t, s.qddd.data());
  SampleValues v;
  evaluate_values(ctx, s, v);
  std::vector<double> g(L.rows());
  constraint_rows(ctx, lim, s, v, g.data());
  for (int r = 0; r < L.rows(); ++r) {
    ASSERT_TRUE(std::isfinite(g[r]));
    double value = g[r], score = g[r] - kRowTolerance;
    if (L.is_collision(r)) {
      const int e = family_member(L, r);
      value = e < 0 ? v.self.distance : v.external[e].distance;
      if (!std::isfinite(value)) continue;
      const double required = e < 0 ? lim.self_min_m : lim.external_min_m[e];
      score = ((required - value) - kClearanceTolerance) * 100.0;
      ref.min_clearance_m = std::min(ref.min_clearance_m, value);
    } else {
      ref.max_violation = std::max(ref.max_violation, value);
    }
    const std::string family = family_name(row_family(L, r));
    const auto seen = ref.family_worst.find(family);
    if (seen == ref.family_worst.end())
      ref.family_worst[family] = value;
    else
      seen->second = L.is_collision(r) ? std::min(seen->second, value) : std::max(seen->second, value);
    if (score > 0.0) ref.success = false;
    if (score > ref.worst_score) {
      ref.worst_score = score;
      ref.worst_time = t;
      ref.worst_value = value;
      ref.worst_row = r;
    }
  }
}

// The trajectories judged: straight lines twice too fast and twice too slow (dynamic misses, clear or
// grazing paths), the paper's random guesses (deep penetrations: the clearance rows are the worst), and one
// solved plan (every limit held, many links near an obstacle: the verdict's unmeasured far links must not
// hide the minimum).
std::vector<std::pair<std::string, std::vector<double>>> judged(const TrajectoryProblem& problem) {
  const double T0 = duration_estimate(problem);
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const double T : {0.5 * T0, 2.0 * T0})
    out.emplace_back("straight line T " + std::to_string(T), straight_line_guess(problem, T));
  for (const std::uint64_t seed : {1u, 2u})
    out.emplace_back("paper guess seed " + std::to_string(seed), paper_guess(problem, seed));
  SolverOptions o;
  o.solver = Solver::kSqp;
  const Plan p = solve(problem, o, straight_line_guess(problem, T0));
  out.emplace_back("solved plan (" + std::string(p.success ? "passes" : "fails") + ")", p.z);
  return out;
}

TEST(Feasibility, VerdictEqualsEveryPointEvaluatedOnItsOwn) {
  int failed = 0, passed = 0;
  for (const int task : {0, 3}) {
    const TrajectoryProblem problem = test::kitchen_problem(task);
    for (const auto& [what, z] : judged(problem)) {
      SCOPED_TRACE("task " + std::to_string(task) + ", " + what);
      const SplineTrajectory traj = problem.trajectory(z.data());
      const FeasibilityReport report = check_feasibility(problem, traj);
      Reference ref;
      for (const SampleBasis& b : problem.samples()) sample(problem, traj, b.u, ref);
      const int fine = problem.num_samples() * 10;
      for (int k = 0; k <= fine; ++k) sample(problem, traj, static_cast<double>(k) / fine, ref);
      EXPECT_EQ(report.family_worst, ref.family_worst);
      passed += report.success;
      EXPECT_TRUE(report.finite);
      EXPECT_EQ(report.success, ref.success);
      EXPECT_EQ(report.max_violation, ref.max_violation);
      EXPECT_EQ(report.min_clearance_m, ref.min_clearance_m);
      EXPECT_EQ(report.worst.time_s, ref.worst_time);
      EXPECT_EQ(report.worst.value, ref.worst_value);
      EXPECT_EQ(report.worst.name, problem.row_name(ref.worst_row));
      failed += !report.success;
    }
  }
  EXPECT_GT(failed, 0);  // the twice-too-fast straight lines break a limit: the worst row is a real miss
  EXPECT_GT(passed,
            0);  // and the solved plans hold every limit: the minimum of a passing plan is checked too
}

// The kitchen's UR5e with every joint's jerk (or torque rate) limited to `limit`.
World rate_limited_kitchen(double JointLimits::*which, double limit) {
  RobotModel robot = test::kitchen().robot;
  for (Body& b : robot.bodies) b.limits.*which = limit;
  return World(std::move(robot), test::kitchen().scene);
}

// A rate family (jerk, torque rate) is judged against the true limits, equals the independent reference, and
// names itself in the verdict: on a slow straight line, with limits far below and above its peak.
void expect_rate_family_judged(double JointLimits::*which, const std::string& family) {
  const Task& task = test::kitchen().tasks.tasks[3];
  const TrajectoryProblem plain(test::kitchen().world, task.start, task.goal, ProblemOptions{});
  const SplineTrajectory slow = plain.trajectory(straight_line_guess(plain, 2.0 * duration_estimate(plain)).data());
  // Without the limits there is no such family at all.
  EXPECT_EQ(check_feasibility(plain, slow).family_worst.count(family), 0u);
  double peak = 0.0;  // the slow line's largest value, densely sampled
  for (int k = 0; k <= 2000; ++k) {
    SampleState s;
    const double t = slow.duration * k / 2000.0;
    slow.evaluate(t, s.q.data(), s.qd.data(), s.qdd.data());
    slow.evaluate_jerk(t, s.qddd.data());
    std::array<double, kMaxJoints> rate{};
    if (family == "torque_rate") torque_rate(plain.robot(), s, rate.data());
    for (int j = 0; j < plain.dof(); ++j) peak = std::max(peak, std::abs(family == "jerk" ? s.qddd[j] : rate[j]));
  }
  ASSERT_GT(peak, 0.0);
  for (const double factor : {0.01, 2.0}) {  // limits far below (the worst row by far) and above the peak
    SCOPED_TRACE(family + " limit " + std::to_string(factor) + " x the peak");
    const World world = rate_limited_kitchen(which, factor * peak);
    const TrajectoryProblem problem(world, task.start, task.goal, ProblemOptions{});
    const SplineTrajectory traj = problem.trajectory(plain.z_from(slow).data());
    const FeasibilityReport report = check_feasibility(problem, traj);
    Reference ref;
    for (const SampleBasis& b : problem.samples()) sample(problem, traj, b.u, ref);
    const int fine = problem.num_samples() * 10;
    for (int k = 0; k <= fine; ++k) sample(problem, traj, static_cast<double>(k) / fine, ref);
    EXPECT_EQ(report.family_worst, ref.family_worst);
    EXPECT_EQ(report.success, ref.success);
    ASSERT_EQ(report.family_worst.count(family), 1u);
    // The verdict's grid finds the peak to within its spacing: the row is ~ peak / limit - 1.
    EXPECT_NEAR(report.family_worst.at(family), 1.0 / factor - 1.0, 0.02 / factor);
    if (factor < 1.0) {
      EXPECT_FALSE(report.success);
      EXPECT_EQ(report.worst.name.rfind(family + "[", 0), 0u) << report.worst.name;
    }
  }
}

TEST(Feasibility, JerkRowsAreJudgedAgainstTheTrueLimitsAndNamedInTheVerdict) {
  expect_rate_family_judged(&JointLimits::jerk, "jerk");
}

TEST(Feasibility, TorqueRateRowsAreJudgedAgainstTheTrueLimitsAndNamedInTheVerdict) {
  expect_rate_family_judged(&JointLimits::torque_rate, "torque_rate");
}

}  // namespace
}  // namespace knotspan
