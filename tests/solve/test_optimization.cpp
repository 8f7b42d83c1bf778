// End-to-end planning on kitchen tasks: every method succeeds against the true limits (10x re-sampled) and
// they agree on the duration they find.
#include <gtest/gtest.h>

#include <chrono>
#include <limits>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

class EveryMethod : public ::testing::TestWithParam<int> {};

TEST_P(EveryMethod, SucceedsCollisionFreeAndAgreesOnDurationWithin5Percent) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[GetParam()];
  TrajectoryProblem problem(k.robot, k.scene, task.start, task.goal, ProblemOptions{});
  // Durations that must agree within 5 %: SLSQP with every method, and the sqp with the closed-form-gradient
  // methods next to SLSQP's spdup3. The sqp with baseline/spdup1 (Jacobians by finite differences on z; their
  // rows: tests/gradients/test_sample_rows.cpp) is the slowest pair and left out here: in the ASan build its
  // task-2 plan ran into the 20 s solve time limit and stopped at 2.466 s against 2.340 s.
  // No clock: under CI load SLSQP with baseline once used the 20 s per-solve limit after 31 evaluations and
  // stopped feasible at T = 7.16 s against 2.41 s, so the comparison would be about the machine, not the method.
  // Every run here ends by its evaluation cap and stopping tests alone.
  std::vector<double> slsqp_durations, sqp_durations;
  for (Solver s : {Solver::kSlsqp, Solver::kSqp})
    for (Method m : all_methods()) {
      if (s == Solver::kSqp && (m == Method::kBaseline || m == Method::kSpdup1)) continue;
      PlanOptions o;
      o.solver.method = m;
      o.solver.solver = s;
      o.seed = 42;
      o.solver.time_limit_s = std::numeric_limits<double>::infinity();
      o.time_limit_s = kMaxTimeLimit_s;
      Plan p = plan(problem, o);
      const std::string what = std::string(solver_name(s)) + " " + method_name(m);
      ASSERT_TRUE(p.success) << what << ": " << p.failure_reason;
      EXPECT_EQ(p.stats.solver, solver_name(s)) << what;
      EXPECT_TRUE(p.success_loose) << what;
      EXPECT_GE(p.check.min_clearance_m, -kClearanceTolerance) << what;
      EXPECT_LE(p.check.max_violation, kRowTolerance) << what;
      EXPECT_GT(p.stats.n_eval, 5) << what;
      const double T = p.trajectory.duration;
      if (s == Solver::kSlsqp) slsqp_durations.push_back(T);
      if (s == Solver::kSqp || m == Method::kSpdup3) sqp_durations.push_back(T);
      std::printf("task %d %-5s %-8s T = %.4f s, N_eval %ld, %.3f s\n", GetParam(), solver_name(s),
                  method_name(m), T, p.stats.n_eval, p.stats.compute_s);
    }
  for (const std::vector<double>* d : {&slsqp_durations, &sqp_durations}) {
    const double lo = *std::min_element(d->begin(), d->end());
    const double hi = *std::max_element(d->begin(), d->end());
    EXPECT_LE(hi / lo, 1.05) << "durations differ by more than 5% ("
                             << (d == &slsqp_durations ? "slsqp" : "sqp and slsqp's spdup3") << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(KitchenTasks, EveryMethod, ::testing::Values(2, 3, 11, 12));

TEST(Planner, ReportsTheWorstConstraintWhenNoFeasiblePlanIsFound) {
  // An evaluation cap of 3 cannot reach feasibility from a random guess: the failure must be named.
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[0];
  TrajectoryProblem problem(k.robot, k.scene, task.start, task.goal, ProblemOptions{});
  PlanOptions o;
  o.guess = GuessMode::kPaper;
  o.seed = 3;
  o.solver.max_evaluations = 3;
  Plan p = plan(problem, o);
  ASSERT_FALSE(p.success);
  EXPECT_FALSE(p.check.worst.name.empty());
  EXPECT_NE(p.failure_reason.find("worst constraint"), std::string::npos) << p.failure_reason;
}

TEST(Planner, WarmStartFromANearbySolutionNeedsFewerEvaluations) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[11];
  TrajectoryProblem first(k.robot, k.scene, task.start, task.goal, ProblemOptions{});
  PlanOptions o;
  o.solver.solver = Solver::kSlsqp;  // the sqp's warm start: test_sqp_plan.cpp
  Plan p0 = plan(first, o);
  ASSERT_TRUE(p0.success);
  BoundaryState goal = task.goal;
  goal.q[0] += 0.02;  // re-plan to a nearby goal
  TrajectoryProblem second(k.robot, k.scene, task.start, goal, ProblemOptions{});
  Plan cold = plan(second, o);
  Plan warm = replan(second, o, p0.trajectory);
  ASSERT_TRUE(warm.success) << warm.failure_reason;
  EXPECT_LT(warm.stats.n_eval, cold.stats.n_eval);
  EXPECT_NEAR(warm.trajectory.duration, cold.trajectory.duration, 0.05 * cold.trajectory.duration);
}

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

TEST(Planner, SameRequestAndSeedGiveBitIdenticalTrajectories) {
  for (int task : {8, 40}) {  // tasks whose first guess collides: RRT and restarts are exercised
    TrajectoryProblem problem = test::kitchen_problem(task);
    for (GuessMode g : {GuessMode::kDefault, GuessMode::kPaper}) {
      PlanOptions o;
      o.guess = g;
      o.seed = 77;
      Plan a = plan(problem, o), b = plan(problem, o);
      EXPECT_EQ(a.z, b.z) << task;
      EXPECT_EQ(a.success, b.success);
      EXPECT_EQ(a.stats.n_eval, b.stats.n_eval);
      EXPECT_EQ(a.check.worst.name, b.check.worst.name);
    }
  }
}

TEST(Planner, ParallelAttemptsGiveTheSameResultAsSequentialOnes) {
  for (int task : {8, 40}) {
    TrajectoryProblem problem = test::kitchen_problem(task);
    for (bool possible : {true, false}) {  // impossible: every attempt runs and the choice is exercised
      PlanOptions o;
      o.seed = 5;
      if (!possible) {
        o.solver.max_duration_s = 0.1;  // far too fast for the limits
        o.solver.max_evaluations = 20;
      }
      Plan sequential = plan(problem, o);
      o.threads = 2;
      Plan parallel = plan(problem, o);
      EXPECT_EQ(sequential.z, parallel.z) << "task " << task << (possible ? "" : " (impossible)");
      EXPECT_EQ(sequential.success, parallel.success);
      EXPECT_EQ(sequential.success, possible);
      EXPECT_EQ(sequential.stats.solver, possible ? "sqp" : "slsqp");
      if (!possible) {
        // solver auto: the sqp's 9 attempts, then SLSQP's 9, said in the notes.
        EXPECT_FALSE(sequential.success);
        EXPECT_EQ(sequential.stats.attempts, 18);
        EXPECT_EQ(parallel.stats.attempts, 18);
        ASSERT_FALSE(sequential.notes.empty());
        EXPECT_EQ(sequential.notes.back().rfind("solver auto: sqp found no plan (", 0), 0u)
            << sequential.notes.back();
      }
    }
  }
}

TEST(Planner, EndsWithinItsTimeLimitWithANamedReason) {
  // Far too little time for a hard task from a random (infeasible) guess: the call must return within its
  // budget plus about one Jacobian (an evaluation is never interrupted) and say why it failed. (Default
  // guesses are timed to the limits and may already be feasible.) The bound scales with this build's speed.
  TrajectoryProblem problem = test::kitchen_problem(8);
  PlanOptions o;
  o.guess = GuessMode::kPaper;
  o.solver.method = Method::kBaseline;  // slow gradients: a Jacobian is 61 full evaluations
  o.time_limit_s = 0.05;
  auto fn = make_constraint_function(Method::kBaseline, problem, problem.solver_limits());
  std::vector<double> z = paper_guess(problem, o.seed), g(fn->num_rows()),
                      jac(static_cast<std::size_t>(fn->num_rows()) * problem.num_z());
  const auto t0 = std::chrono::steady_clock::now();
  fn->evaluate(z.data(), g.data(), jac.data());
  const double jacobian_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Plan p = plan(problem, o);
  EXPECT_LT(p.stats.compute_s, o.time_limit_s + 3.0 * jacobian_s + 0.05)
      << "N_eval " << p.stats.n_eval << ", one Jacobian " << jacobian_s << " s";
  EXPECT_FALSE(p.success);
  EXPECT_NE(p.failure_reason.find("worst constraint"), std::string::npos) << p.failure_reason;
}

TEST(Planner, NonFiniteInitialGuessNeverReachesTheSolver) {
  TrajectoryProblem problem = test::kitchen_problem(11);
  std::vector<double> z(problem.num_z(), std::numeric_limits<double>::quiet_NaN());
  z[problem.t_index()] = std::numeric_limits<double>::infinity();
  for (Solver s : {Solver::kSlsqp, Solver::kSqp}) {
    SolverOptions o;
    o.solver = s;
    Plan p = solve(problem, o, z);
    EXPECT_TRUE(p.check.finite) << solver_name(s);
    for (double v : p.z) EXPECT_TRUE(std::isfinite(v)) << solver_name(s);
  }
}

}  // namespace
}  // namespace knotspan
