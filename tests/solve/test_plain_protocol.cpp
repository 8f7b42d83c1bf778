// `--guess paper --plain`: the paper's protocol as it ran it, one SLSQP call and NLopt's answer as it stands.
#include <gtest/gtest.h>

#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

TEST(PlainProtocol, IsOneSlsqpCallStoppedByNloptsOwnTests) {
  const TrajectoryProblem p = test::kitchen_problem(3);
  PlanOptions o;
  o.guess = GuessMode::kPaper;
  o.seed = 7;
  o.solver.plain = true;
  const Plan plain = plan(p, o);
  EXPECT_EQ(plain.stats.attempts, 1);
  // knotspan's own convergence test never stops a plain run.
  EXPECT_NE(plain.stats.solver_status, "CONVERGED");
  // Every row is handed to SLSQP, position rows included.
  EXPECT_EQ(plain.stats.solver_rows, p.num_spans() * p.rows_per_sample());
  o.solver.plain = false;
  const Plan driven = plan(p, o);
  EXPECT_LT(driven.stats.solver_rows, plain.stats.solver_rows);
}

}  // namespace
}  // namespace knotspan
