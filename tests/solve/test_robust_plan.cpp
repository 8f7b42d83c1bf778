// A robust plan (--robust payload=0..5,inertia=0.1) on kitchen tasks: it passes its verdict, and every plant of
// the spec (payloads of 0 or 5 kg with the CoM on the 0.1 m sphere around the TCP, link masses and inertias
// scaled by 0.9 or 1.1, attached as the planner attaches a payload) stays within the torque limits at 1000
// instants along it, checked by plain RNEA on each plant. The nominal plan of a task whose torque binds does
// not: some such plant exceeds a limit on it, so the check has teeth.
#include <gtest/gtest.h>

#include <random>

#include "planner/robot/dynamics.hpp"
#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

ProblemOptions robust_options() {
  ProblemOptions o;
  o.robust.has_payload = true;
  o.robust.payload_max_kg = 5.0;
  o.robust.inertia_fraction = 0.1;
  return o;
}

// Extreme plants of the spec (corners of its ranges), the same for every call.
std::vector<RobotModel> extreme_plants(const RobotModel& robot, int count) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto corner = [&] { return u(rng) < 0.0 ? -1.0 : 1.0; };
  std::vector<RobotModel> plants;
  for (int k = 0; k < count; ++k) {
    RobotModel m = robot;
    for (Body& b : m.bodies) {
      b.mass *= 1.0 + 0.1 * corner();
      b.inertia_com *= 1.0 + 0.1 * corner();
    }
    Payload p;
    p.mass_kg = k % 4 == 0 ? 1e-6 : 5.0;
    p.com_m = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    attach_payload(p, m);
    plants.push_back(std::move(m));
  }
  return plants;
}

// The largest |tau_j| / effort_j over the plants and 1000 instants of the plan.
double worst_torque_ratio(const std::vector<RobotModel>& plants, const SplineTrajectory& traj) {
  const int n = traj.dof();
  double worst = 0.0;
  std::array<double, kMaxJoints> q, qd, qdd, tau;
  for (int k = 0; k <= 1000; ++k) {
    traj.evaluate(traj.duration * k / 1000.0, q.data(), qd.data(), qdd.data());
    for (const RobotModel& m : plants) {
      rnea(m, q.data(), qd.data(), qdd.data(), tau.data());
      for (int j = 0; j < n; ++j) worst = std::max(worst, std::abs(tau[j]) / m.bodies[j].limits.effort);
    }
  }
  return worst;
}

TEST(RobustPlan, EveryPlantOfTheSpecStaysWithinTheTorqueLimitsAlongARobustPlan) {
  const test::Kitchen& k = test::kitchen();
  const std::vector<RobotModel> plants = extreme_plants(k.robot, 48);
  int torque_bound_nominal = 0;
  for (int task : {3, 27}) {
    const Task& t = k.tasks.tasks[task];
    const TrajectoryProblem nominal(k.world, t.start, t.goal, ProblemOptions{}),
      robust(k.world, t.start, t.goal, robust_options());
    const Plan a = plan(nominal, PlanOptions{}), b = plan(robust, PlanOptions{});
    ASSERT_TRUE(a.success) << a.failure_reason;
    ASSERT_TRUE(b.success) << b.failure_reason;
    const double robust_ratio = worst_torque_ratio(plants, b.trajectory);
    EXPECT_LE(robust_ratio, 1.0) << "task " << task;
    torque_bound_nominal += worst_torque_ratio(plants, a.trajectory) > 1.0;
    // Holding more plants costs time, never saves it (up to the solver's tolerance on T).
    EXPECT_GE(b.trajectory.duration, a.trajectory.duration * (1.0 - 1e-3)) << "task " << task;
  }
  EXPECT_GE(torque_bound_nominal, 1) << "no nominal plan exceeds a limit for any plant: the check has no teeth";
}

}  // namespace
}  // namespace knotspan
