// evaluate_motion (what timing a guess reads: frames, torques, TCP speed, no distances) must give exactly
// the motion values of a full evaluation: the guesses, and so every plan, depend on it bit for bit.
#include <gtest/gtest.h>

#include <random>

#include "planner/problem/evaluation.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(EvaluateMotion, EqualsTheFullEvaluationsMotionValues) {
  const TrajectoryProblem problem = test::kitchen_problem(3);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> z(problem.num_z());
    for (double& v : z) v = u(rng);
    z[problem.t_index()] = 0.8 + trial;
    Evaluation full, motion;
    evaluate(problem, problem.solver_limits(), z.data(), full);
    evaluate_motion(problem, z.data(), motion);
    ASSERT_EQ(motion.T, full.T);
    for (int i = 0; i < problem.num_samples(); ++i) {
      for (int j = 0; j < problem.dof(); ++j) {
        ASSERT_EQ(motion.states[i].qd[j], full.states[i].qd[j]);
        ASSERT_EQ(motion.states[i].qdd[j], full.states[i].qdd[j]);
        ASSERT_EQ(motion.values[i].tau[j], full.values[i].tau[j]) << "sample " << i << " joint " << j;
        ASSERT_EQ(motion.values[i].fs.p[j], full.values[i].fs.p[j]);
      }
      ASSERT_EQ(motion.values[i].tcp_speed, full.values[i].tcp_speed);
    }
    EXPECT_GT(full.values[0].tcp_speed + full.values[problem.num_samples() / 2].tcp_speed, 0.0);
  }
}

}  // namespace
}  // namespace knotspan
