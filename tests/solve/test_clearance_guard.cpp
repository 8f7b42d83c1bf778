// The between-sample clearance guard of both solvers (clearance_guard.hpp): when it acts and what it asks of the
// re-solve (with a scripted re-solve, no solver), and on real plans of each solver that passed the verdict a
// hair's breadth from an obstacle and touched it in MuJoCo before the guard covered them.
#include <gtest/gtest.h>

#include <cstdint>

#include "planner/request/task_set.hpp"
#include "planner/solve/clearance_guard.hpp"
#include "planner/solve/feasibility.hpp"
#include "planner/solve/planner.hpp"
#include "planner/world/world.hpp"
#include "support/kitchen.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

const DriverPolicy& policy = kDriverPolicy;

Plan passing_plan(double clearance_m, long evaluations) {
  Plan p;
  p.success = true;
  p.check.success = true;
  p.check.min_clearance_m = clearance_m;
  p.stats.n_eval = evaluations;
  p.z = {1.0};
  return p;
}

struct ScriptedReSolve {
  Plan answer;
  int calls = 0;
  double margin_m = 0.0;  // the solver clearance margin of the last problem it was given
  GuardReSolve fn() {
    return [this](const TrajectoryProblem& tighter, const Plan&) {
      ++calls;
      margin_m = tighter.options().solver_clearance_margin_m;
      return answer;
    };
  }
};

TEST(ClearanceGuard, APlanWithTheShareOfTheMarginOrAFailedOneIsLeftAlone) {
  const TrajectoryProblem problem = test::kitchen_problem(0);
  const double floor_m = problem.options().solver_clearance_margin_m / 3.0;  // the policy's share, 1/3
  ASSERT_DOUBLE_EQ(policy.guard_min_clearance_share * problem.options().solver_clearance_margin_m, floor_m);
  ScriptedReSolve re;
  re.answer = passing_plan(1e-3, 10);
  const Plan kept = guard_clearance(problem, SolverOptions{}, passing_plan(1.001 * floor_m, 50), re.fn());
  EXPECT_EQ(re.calls, 0);
  EXPECT_EQ(kept.stats.n_eval, 50);
  Plan failed = passing_plan(1e-5, 50);
  failed.success = false;
  EXPECT_EQ(guard_shortfall_m(problem, failed, policy), 0.0);
  guard_clearance(problem, SolverOptions{}, failed, re.fn());
  EXPECT_EQ(re.calls, 0);
}

TEST(ClearanceGuard, AShortPlanIsReSolvedWithTheMarginRaisedBeyondTheShortfall) {
  const TrajectoryProblem problem = test::kitchen_problem(0);
  const double margin_m = problem.options().solver_clearance_margin_m;
  const double clearance_m = 6.5e-5;  // kitchen task 2, SLSQP, a paper guess (below)
  const double shortfall_m = margin_m / 3.0 - clearance_m;
  EXPECT_NEAR(guard_shortfall_m(problem, passing_plan(clearance_m, 1), policy), shortfall_m, 1e-15);
  ScriptedReSolve re;
  re.answer = passing_plan(6e-4, 30);
  const Plan p = guard_clearance(problem, SolverOptions{}, passing_plan(clearance_m, 50), re.fn());
  EXPECT_EQ(re.calls, 1);
  // The re-solve aims above the floor by more than the shortfall: 2 x the shortfall + 0.5 mm.
  EXPECT_NEAR(re.margin_m, margin_m + 2.0 * shortfall_m + 5e-4, 1e-15);
  EXPECT_DOUBLE_EQ(p.check.min_clearance_m, 6e-4);
  EXPECT_EQ(p.stats.n_eval, 80);  // the work of both
}

TEST(ClearanceGuard, AReSolveThatFailsOrKeepsLessClearanceIsNotTakenButItsWorkIsCounted) {
  const TrajectoryProblem problem = test::kitchen_problem(0);
  ScriptedReSolve closer;
  closer.answer = passing_plan(5e-5, 30);
  const Plan a = guard_clearance(problem, SolverOptions{}, passing_plan(6.5e-5, 50), closer.fn());
  EXPECT_DOUBLE_EQ(a.check.min_clearance_m, 6.5e-5);
  EXPECT_EQ(a.stats.n_eval, 80);
  // A failed re-solve whose miss is not slight (a deep penetration) ends the guard after one solve.
  ScriptedReSolve failing;
  failing.answer = passing_plan(-0.2, 30);
  failing.answer.success = false;
  failing.answer.check.success = false;
  failing.answer.check.worst.is_clearance = true;
  failing.answer.check.worst.value = -0.2;
  const Plan b = guard_clearance(problem, SolverOptions{}, passing_plan(6.5e-5, 50), failing.fn());
  EXPECT_TRUE(b.success);
  EXPECT_DOUBLE_EQ(b.check.min_clearance_m, 6.5e-5);
  EXPECT_EQ(failing.calls, 1);
  EXPECT_EQ(b.stats.n_eval, 80);
}

// Real plans: SLSQP on kitchen task 2 from a paper guess passed the verdict with 0.065 mm (0.032 mm at 1000x
// re-sampling) and hit the counter in MuJoCo; the sqp on UR10e bookshelf task 6 kept 0.04 mm and touched a
// board. Both now keep the share of the margin, also between the verdict's samples.
TEST(ClearanceGuard, EverySolversPlanKeepsTheShareOfTheMarginBetweenSamples) {
  const double floor_m = ProblemOptions{}.solver_clearance_margin_m / 3.0;
  {
    const TrajectoryProblem problem = test::kitchen_problem(2);
    PlanOptions o;
    o.solver.solver = Solver::kSlsqp;
    o.guess = GuessMode::kPaper;
    o.seed = 7486034681667726625ULL;
    const Plan p = plan(problem, o);
    ASSERT_TRUE(p.success) << p.failure_reason;
    EXPECT_EQ(p.stats.solver, "slsqp");
    EXPECT_GE(p.check.min_clearance_m, floor_m);
    EXPECT_GE(check_feasibility(problem, p.trajectory, 100).min_clearance_m, 0.8 * floor_m);
  }
  {
    const World w = World::load(RobotFiles{test::source_path("models/ur10e.urdf"), "", "", ""},
                                test::source_path("scenes/bookshelf.yaml"));
    const TaskSet tasks = TaskSet::load(test::source_path("scenes/bookshelf_tasks_ur10e.yaml"), w.robot());
    const TrajectoryProblem problem(w, tasks.tasks[6].start, tasks.tasks[6].goal, ProblemOptions{});
    PlanOptions o;
    o.solver.solver = Solver::kSqp;
    const Plan p = plan(problem, o);
    ASSERT_TRUE(p.success) << p.failure_reason;
    EXPECT_EQ(p.stats.solver, "sqp");
    EXPECT_GE(p.check.min_clearance_m, floor_m);
    EXPECT_GE(check_feasibility(problem, p.trajectory, 100).min_clearance_m, 0.8 * floor_m);
  }
}

}  // namespace
}  // namespace knotspan
