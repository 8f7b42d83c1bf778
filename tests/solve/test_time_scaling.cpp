// The re-timed guess sits exactly at the requested share of the binding dynamic limit, and its rows scale
// with T as the model says (so SQP starts inside the limits, not at a guessed time scale).
#include <gtest/gtest.h>

#include <algorithm>

#include "planner/problem/evaluation.hpp"
#include "planner/solve/initial_guess.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

// Largest |y| / limit over the dynamic rows (velocity, acceleration, torque, TCP speed) of every sample.
double dynamic_usage(const TrajectoryProblem& p, const std::vector<double>& z) {
  Evaluation e;
  e.resize(p);
  evaluate(p, p.solver_limits(), z.data(), e);
  const LimitSet& l = p.solver_limits();
  double u = 0.0;
  for (int i = 0; i < p.num_samples(); ++i) {
    for (int j = 0; j < p.dof(); ++j)
      u = std::max({u, std::abs(e.states[i].qd[j]) / l.qd_max[j], std::abs(e.states[i].qdd[j]) / l.qdd_max[j],
                    std::abs(e.values[i].tau[j]) / l.tau_max[j]});
    u = std::max(u, e.values[i].tcp_speed / l.tcp_max);
  }
  return u;
}

TEST(TimeScaledGuess, UsesTheRequestedShareOfTheBindingLimit) {
  for (int task : {0, 5, 17, 40}) {
    TrajectoryProblem p = test::kitchen_problem(task);
    for (double T0 : {0.3, 5.0}) {  // far too fast and far too slow
      const std::vector<double> z = time_scaled_guess(p, straight_line_guess(p, T0), 0.97, 0.02, 120.0);
      EXPECT_NEAR(dynamic_usage(p, z), 0.97, 2e-3) << "task " << task << " from T0 = " << T0;
      // Only T changes.
      const std::vector<double> line = straight_line_guess(p, T0);
      EXPECT_TRUE(std::equal(z.begin(), z.end() - 1, line.begin()));
    }
  }
}

TEST(TimeScaledGuess, RespectsTheDurationBounds) {
  TrajectoryProblem p = test::kitchen_problem(3);
  const std::vector<double> z = time_scaled_guess(p, straight_line_guess(p, 1.0), 0.97, 0.02, 0.1);
  EXPECT_DOUBLE_EQ(z[p.t_index()], 0.1);
}

}  // namespace
}  // namespace knotspan
