// The structured SQP (--solver sqp) on kitchen tasks: every returned plan passes the verdict and satisfies
// the KKT conditions (re-checked here from scratch at the plan's z), SLSQP's optimum as a reference duration,
// identical results for any attempt-thread count, the warm start, and named failures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_driver.hpp"
#include "planner/solve/sqp_nlp.hpp"
#include "planner/sqp/qp.hpp"
#include "planner/sqp/sqp_solver.hpp"
#include "planner/request/task_set.hpp"
#include "planner/world/world.hpp"
#include "support/kitchen.hpp"
#include "support/plan_notes.hpp"
#include "support/test_paths.hpp"

namespace knotspan {
namespace {

PlanOptions sqp_options() {
  PlanOptions o;
  o.solver.solver = Solver::kSqp;
  return o;
}

class SqpTasks : public ::testing::TestWithParam<int> {};

TEST_P(SqpTasks, PlanPassesVerdictAndKktAndIsNoLongerThanSlsqp) {
  const TrajectoryProblem problem = test::kitchen_problem(GetParam());
  const Plan p = plan(problem, sqp_options());
  ASSERT_TRUE(p.success) << p.failure_reason;
  EXPECT_EQ(p.stats.solver_status, "CONVERGED");  // its KKT test passed, not a stall that happens to be feasible
  ASSERT_TRUE(p.sqp_warm);
  // KKT at the returned z, recomputed here from the rows, the Jacobian and the QP at z with the final model
  // (whose multipliers are the NLP's estimate and whose first-order decrease −cᵀd bounds what the
  // linearisation can still gain), and held to the solver's own tolerance ε (convergence.hpp), not a looser
  // one.
  SolverOptions so;
  KnotspanNlp nlp(problem, so);
  const Eigen::VectorXd z =
      Eigen::Map<const Eigen::VectorXd>(p.z.data(), static_cast<Eigen::Index>(p.z.size()));
  Eigen::VectorXd g;
  Eigen::MatrixXd J;
  nlp.evaluate(z, g, J);
  sqp::QpProblem qp{p.sqp_warm->hessian, nlp.cost(), J, -g, nlp.lower() - z, nlp.upper() - z};
  const sqp::QpResult r = sqp::solve_qp(qp);
  ASSERT_EQ(r.status, sqp::QpStatus::kOptimal) << sqp::qp_status_name(r.status);
  const sqp::KktResiduals qp_kkt = sqp::kkt_residuals(qp, r);
  EXPECT_LE(qp_kkt.stationarity, 1e-8 * (1.0 + r.lambda.sum()));
  const double eps = sqp::KktTolerances{}.optimality;
  const Eigen::VectorXd c = nlp.cost();
  const double objective = std::abs(c.dot(z));
  EXPECT_LE((g.array() / nlp.tolerances().array()).maxCoeff(), 1.0) << "a row past its acceptance tolerance";
  EXPECT_GE(r.lambda.minCoeff(), 0.0);
  EXPECT_GE(r.mu_lower.minCoeff(), 0.0);
  EXPECT_GE(r.mu_upper.minCoeff(), 0.0);
  const Eigen::VectorXd jl = J.transpose() * r.lambda;
  const double stationarity = (c + jl - r.mu_lower + r.mu_upper).cwiseAbs().maxCoeff() /
                              (c.cwiseAbs().maxCoeff() + jl.cwiseAbs().maxCoeff());
  const double complementarity = r.lambda.dot(g.cwiseAbs()) / objective;
  const double decrease = -c.dot(r.d) / objective;
  EXPECT_LE(complementarity, eps);
  // Stationary, or the linearised problem cannot shorten T by more than ε while the multipliers still
  // explain most of the objective's gradient (the solver's alternative test, convergence.hpp).
  EXPECT_TRUE(stationarity <= eps || (decrease <= eps && stationarity <= sqp::KktTolerances{}.loose_stationarity))
      << "stationarity " << stationarity << ", decrease " << decrease;

  PlanOptions slsqp;
  slsqp.solver.solver = Solver::kSlsqp;
  const Plan s = plan(problem, slsqp);
  ASSERT_TRUE(s.success);
  EXPECT_LE(p.trajectory.duration, 1.02 * s.trajectory.duration);
}

INSTANTIATE_TEST_SUITE_P(KitchenTasks, SqpTasks, ::testing::Values(1, 2, 7, 15));

// Nlp::relax_far_rows: links certainly far from every obstacle are not measured, yet the SQP's iterates are
// those of the all-exact evaluation bit for bit (the rows left out enter neither its QPs nor its merit).
TEST(SqpPlanner, UnmeasuredFarLinksLeaveTheIteratesUnchanged) {
  for (const int task : {0, 9, 33}) {
    SCOPED_TRACE("task " + std::to_string(task));
    const TrajectoryProblem problem = test::kitchen_problem(task);
    const std::vector<double> guess = straight_line_guess(problem, duration_estimate(problem));
    const Eigen::VectorXd z0 = Eigen::Map<const Eigen::VectorXd>(guess.data(), static_cast<Eigen::Index>(guess.size()));
    // No clock: an Nlp's time limit runs from its construction, and a slow machine (a sanitizer build on CI)
    // once stopped the second solve at 20 s that the first had half used, so the two compared different work.
    SolverOptions so;
    so.time_limit_s = std::numeric_limits<double>::infinity();
    sqp::SqpOptions exact;
    exact.relax_far_rows = false;
    KnotspanNlp exact_nlp(problem, so);
    const sqp::SqpResult a = sqp::solve_sqp(exact_nlp, z0, exact);
    KnotspanNlp relaxed_nlp(problem, so);
    const sqp::SqpResult b = sqp::solve_sqp(relaxed_nlp, z0, sqp::SqpOptions{});
    EXPECT_NE(a.status, sqp::SqpStatus::kStopped);
    EXPECT_EQ(sqp::sqp_status_name(a.status), std::string(sqp::sqp_status_name(b.status)));
    EXPECT_EQ(a.stats.evaluations, b.stats.evaluations);
    EXPECT_EQ(a.stats.iterations, b.stats.iterations);
    ASSERT_EQ(a.z.size(), b.z.size());
    EXPECT_TRUE((a.z.array() == b.z.array()).all());

    // The values themselves: exact within the ε-active set and at the rows asked for, beyond it otherwise.
    const double activity = sqp::SqpOptions{}.activity;
    KnotspanNlp nlp(problem, so);
    Eigen::VectorXd ge, gr, gk;
    nlp.values(z0, ge);
    nlp.relax_far_rows(activity, {});
    nlp.values(z0, gr);
    int unmeasured = -1, differ = 0;
    for (Eigen::Index i = 0; i < ge.size(); ++i) {
      const double edge = -activity * nlp.tolerances()[i];
      if (ge[i] >= edge) {
        ASSERT_EQ(gr[i], ge[i]) << "row " << i;
      } else {
        ASSERT_LT(gr[i], edge) << "row " << i;
      }
      if (gr[i] != ge[i]) {
        ++differ;
        unmeasured = static_cast<int>(i);
      }
    }
    EXPECT_GT(differ, ge.size() / 20);  // the point of it: many links are far from everything
    ASSERT_GE(unmeasured, 0);
    nlp.relax_far_rows(activity, {unmeasured});
    nlp.values(z0, gk);
    EXPECT_EQ(gk[unmeasured], ge[unmeasured]);
  }
}

// Elastic mode's own slacks for the most violated rows (SqpOptions::row_slacks). Kitchen task 2 from one of
// the paper protocol's random guesses: with one slack for every row the SQP stops after ~20 iterations with
// the wrist 0.3 m inside the counter (the linearisation asks every violated row to shrink by one share, and
// some cannot), with a slack per most violated row it reaches a plan feasible at every sample.
TEST(SqpPlanner, ElasticSlacksOfTheirOwnLeaveAnInfeasibleStartThatOneSlackCannot) {
  const TrajectoryProblem problem = test::kitchen_problem(2);
  const std::vector<double> guess = paper_guess(problem, 7486034681667726625ULL);
  const Eigen::VectorXd z0 = Eigen::Map<const Eigen::VectorXd>(guess.data(), static_cast<Eigen::Index>(guess.size()));
  SolverOptions so;
  so.time_limit_s = std::numeric_limits<double>::infinity();
  sqp::SqpOptions one;
  one.row_slacks = 0;
  KnotspanNlp one_nlp(problem, so);
  const sqp::SqpResult a = sqp::solve_sqp(one_nlp, z0, one);
  EXPECT_EQ(a.status, sqp::SqpStatus::kInfeasibleQp) << sqp::sqp_status_name(a.status);
  EXPECT_FALSE(a.kkt.primal_ok);
  KnotspanNlp own_nlp(problem, so);
  const sqp::SqpResult b = sqp::solve_sqp(own_nlp, z0, sqp::SqpOptions{});
  EXPECT_TRUE(b.kkt.primal_ok) << sqp::sqp_status_name(b.status) << ", worst row / tolerance " << b.kkt.primal;
  EXPECT_GT(b.stats.elastic_steps, 0);
  const FeasibilityReport r = check_feasibility(problem, problem.trajectory(b.z.data()));
  EXPECT_TRUE(r.success_loose) << r.worst.name << " " << r.worst.value;
  EXPECT_LT(b.z[problem.t_index()], 5.0);
}

TEST(SqpPlanner, SameResultForAnyAttemptThreadCount) {
  const TrajectoryProblem problem = test::kitchen_problem(5);
  PlanOptions one = sqp_options(), two = sqp_options();
  two.threads = 2;
  const Plan a = plan(problem, one), b = plan(problem, two), c = plan(problem, one);
  ASSERT_EQ(a.z.size(), b.z.size());
  EXPECT_EQ(a.z, b.z);  // bit for bit
  EXPECT_EQ(a.z, c.z);
  EXPECT_EQ(a.stats.solver_status, b.stats.solver_status);
}

TEST(SqpPlanner, WarmStartFromPreviousPlanNeedsFewerEvaluations) {
  const auto& k = test::kitchen();
  const Task& task = k.tasks.tasks[11];
  TrajectoryProblem first(k.robot, k.scene, task.start, task.goal, ProblemOptions{});
  const Plan p0 = plan(first, sqp_options());
  ASSERT_TRUE(p0.success) << p0.failure_reason;
  BoundaryState goal = task.goal;
  goal.q[0] += 0.02;
  TrajectoryProblem second(k.robot, k.scene, task.start, goal, ProblemOptions{});
  const Plan cold = plan(second, sqp_options());
  const Plan warm = replan(second, sqp_options(), p0);
  ASSERT_TRUE(warm.success) << warm.failure_reason;
  EXPECT_LT(warm.stats.n_eval, cold.stats.n_eval);
  EXPECT_NEAR(warm.trajectory.duration, cold.trajectory.duration, 0.02 * cold.trajectory.duration);
}

TEST(SqpPlanner, EvaluationBudgetIsANamedFailure) {
  const TrajectoryProblem problem = test::kitchen_problem(4);
  SolverOptions o;
  o.solver = Solver::kSqp;
  o.max_evaluations = 3;
  // From SLSQP's plan: the sqp's own would already be a KKT point for it.
  PlanOptions slsqp;
  slsqp.solver.solver = Solver::kSlsqp;
  const Plan p = solve(problem, o, problem.z_from(plan(problem, slsqp).trajectory));
  EXPECT_EQ(p.stats.solver_status, "ITERATION_LIMIT");
  EXPECT_LE(p.stats.n_eval, 3);
}

TEST(SqpPlanner, SolverNamesParse) {
  EXPECT_EQ(parse_solver("sqp"), Solver::kSqp);
  EXPECT_EQ(parse_solver("slsqp"), Solver::kSlsqp);
  EXPECT_EQ(parse_solver("auto"), Solver::kAuto);
  EXPECT_STREQ(solver_name(Solver::kSqp), "sqp");
  EXPECT_STREQ(solver_name(Solver::kAuto), "auto");
  EXPECT_ANY_THROW(parse_solver("ipopt"));
}

// auto: the sqp in the default mode, SLSQP with the paper's random guesses; explicit choices stand. The plan
// says which one ran.
TEST(SqpPlanner, AutoIsTheSqpInTheDefaultModeAndSlsqpForThePapersGuesses) {
  EXPECT_EQ(PlanOptions{}.solver.solver, Solver::kAuto);
  EXPECT_EQ(resolved_solver(Solver::kAuto, GuessMode::kDefault), Solver::kSqp);
  EXPECT_EQ(resolved_solver(Solver::kAuto, GuessMode::kPaper), Solver::kSlsqp);
  for (GuessMode g : {GuessMode::kDefault, GuessMode::kPaper}) {
    EXPECT_EQ(resolved_solver(Solver::kSlsqp, g), Solver::kSlsqp);
    EXPECT_EQ(resolved_solver(Solver::kSqp, g), Solver::kSqp);
  }
  const TrajectoryProblem problem = test::kitchen_problem(2);
  PlanOptions o;
  EXPECT_EQ(plan(problem, o).stats.solver, "sqp");
  o.guess = GuessMode::kPaper;
  EXPECT_EQ(plan(problem, o).stats.solver, "slsqp");
  o.solver.solver = Solver::kSqp;
  EXPECT_EQ(plan(problem, o).stats.solver, "sqp");
}

// The sqp's plan of kitchen task `task` from the paper protocol's random guess `seed`.
Plan paper_sqp_plan(int task, std::uint64_t seed) {
  PlanOptions o;
  o.solver.solver = Solver::kSqp;
  o.guess = GuessMode::kPaper;
  o.seed = seed;
  return plan(test::kitchen_problem(task), o);
}

using test::noted;

// From these random guesses both solvers first converge to plans that are feasible at every sample, with the
// wrist through the 5 cm cupboard bottom between two of them (-79 / -82 mm): kitchen task 49 with the sqp,
// task 33 with SLSQP. The driver (refinement.cpp) sees the tunnel in the verdict's re-sampling, solves again
// from the same guess at 20 samples per span, and says so; the plan is judged at the problem's 10.
// The denser re-solve may itself end short between samples (kitchen task 49, a paper guess: the sqp's plan
// goes 7.8 cm through the cupboard floor between samples; at 20 samples per span, solved from the guess, the
// elbow ends 4.9 cm short). That miss is what the refinement rounds repair, so the plan is refined from the
// denser one rather than given up with the tunnel.
TEST(SqpPlanner, ADenserReSolveThatMissesSlightlyIsRefinedFromThere) {
  const Plan p = paper_sqp_plan(49, 297);
  ASSERT_TRUE(p.success) << p.failure_reason;
  EXPECT_TRUE(noted(p, "re-solved with 20 samples per span from its guess", "is refined from there"));
  EXPECT_GE(p.check.min_clearance_m, 0.0);
  EXPECT_LT(p.trajectory.duration, 5.0);
}

// A plan that misses a limit only between samples, and still does after the tightened rounds, is solved at
// denser samples from itself first (kitchen task 1, a paper guess: the sqp's plan is 0.05 % over an
// acceleration limit and 1 mm into the cupboard bottom between samples; before, the denser re-solve started
// from the guess, ended at INFEASIBLE_QP, and the run failed).
TEST(SqpPlanner, APlanThatMissesOnlyBetweenSamplesIsReSolvedDenserFromItself) {
  const Plan p = paper_sqp_plan(1, 4373617050511323977ULL);
  ASSERT_TRUE(p.success) << p.failure_reason;
  EXPECT_TRUE(noted(p, "re-solved with 20 samples per span from that plan", "missed acceleration"));
  EXPECT_GE(p.check.min_clearance_m, 0.0);
  EXPECT_LT(p.trajectory.duration, 3.0);  // the same motion (2.59 s), not another path
}

// Where the denser solve from the plan finds no plan, the guess is solved at denser samples as before, and the
// notes say both (kitchen task 2, a paper guess: 2.3 cm into the counter between samples).
TEST(SqpPlanner, ADenserReSolveFromThePlanThatFindsNoPlanFallsBackToTheGuessAndSaysSo) {
  const Plan p = paper_sqp_plan(2, 16433841506160992638ULL);
  EXPECT_TRUE(noted(p, "a re-solve with 20 samples per span from that plan", "found no plan"));
  EXPECT_TRUE(noted(p, "re-solved with 20 samples per span from its guess", "counter_body"));
}

// A denser re-solve that finds no plan either leaves the first plan, and says what was tried (kitchen task 49,
// a paper guess: 8 cm through the cupboard floor between samples, the denser solve stuck 8 cm inside).
TEST(SqpPlanner, ADenserReSolveThatFailsTooIsSaid) {
  const Plan p = paper_sqp_plan(49, 66);
  ASSERT_FALSE(p.success);
  EXPECT_TRUE(noted(p, "re-solved with 20 samples per span", "that solve found no plan either"));
  EXPECT_NE(p.failure_reason.find("cupboard_bottom"), std::string::npos) << p.failure_reason;
}

TEST(SqpPlanner, APlanThatTunnelsBetweenSamplesIsSolvedAgainWithDenserSamples) {
  struct Case {
    Solver solver;
    int task;
    std::uint64_t seed;
  };
  for (const Case& c : {Case{Solver::kSqp, 49, 5}, Case{Solver::kSlsqp, 33, 10900110971832570499ULL}}) {
    const TrajectoryProblem problem = test::kitchen_problem(c.task);
    PlanOptions o;
    o.solver.solver = c.solver;
    o.guess = GuessMode::kPaper;
    o.seed = c.seed;
    const Plan p = plan(problem, o);
    ASSERT_TRUE(p.success) << p.failure_reason;
    bool said = false;
    for (const std::string& n : p.notes)
      said = said || (n.find("re-solved with 20 samples per span") != std::string::npos &&
                      n.find("cupboard_bottom") != std::string::npos);
    EXPECT_TRUE(said) << "task " << c.task;
    EXPECT_GE(p.check.min_clearance_m, 0.0);
    EXPECT_EQ(problem.num_samples(), 110);
    // A replan() of this problem gets the model, not an active set numbered by the denser problem's rows.
    if (c.solver == Solver::kSqp) {
      ASSERT_TRUE(p.sqp_warm);
      EXPECT_TRUE(p.sqp_warm->active.empty());
      EXPECT_FALSE(p.sqp_warm->elements.empty());
    }
  }
}

// At 5 samples per span the sqp's plan for kitchen task 18 is acceptable at every sample but 3.6 mm into the
// dishwasher top between two of them; the margin-raising rounds cannot repair it (each re-solve moves the
// miss), and before this rule every one of the 9 attempts failed so. The samples are too sparse for the
// motion: the driver solves once more at 10 per span, says so, and the plan passes the 5-sample problem's
// verdict (whose re-sampling is 10x finer still).
TEST(SqpPlanner, APlanThatStillMissesBetweenSparseSamplesAfterTheRoundsIsSolvedAgainDenser) {
  ProblemOptions sparse;
  sparse.samples_per_span = 5;
  const TrajectoryProblem problem = test::kitchen_problem(18, sparse);
  const Plan p = plan(problem, sqp_options());
  ASSERT_TRUE(p.success) << p.failure_reason;
  bool said = false;
  for (const std::string& n : p.notes)
    said = said ||
           n.find("re-solved with 10 samples per span from that plan: at 5 the plan went through") != std::string::npos;
  EXPECT_TRUE(said);
  EXPECT_EQ(p.stats.attempts, 1);
  EXPECT_GE(p.check.min_clearance_m, 0.0);
  EXPECT_EQ(problem.num_samples(), 55);
}

// auto in the default mode plans with SLSQP where the sqp's attempts all fail, and says so; an explicit sqp is
// obeyed and fails. Made to happen with real options: one attempt (--restarts 0) and 25 evaluations a solve
// (--max-evaluations 25), where the sqp on kitchen task 46 ends at its iteration limit 36 % over the TCP
// speed limit, and SLSQP's rounds and re-solves, each within 25 evaluations, reach a plan.
TEST(SqpPlanner, AutoPlansWithSlsqpWhereTheSqpFindsNoPlanAndSaysSo) {
  const TrajectoryProblem problem = test::kitchen_problem(46);
  PlanOptions o;
  o.restarts = 0;
  o.solver.max_evaluations = 25;
  PlanOptions sqp_only = o;
  sqp_only.solver.solver = Solver::kSqp;
  const Plan sqp = plan(problem, sqp_only);
  ASSERT_FALSE(sqp.success) << "the sqp now plans this one: the fallback needs another case";
  EXPECT_EQ(sqp.stats.solver, "sqp");
  const Plan automatic = plan(problem, o);
  ASSERT_TRUE(automatic.success) << automatic.failure_reason;
  EXPECT_EQ(automatic.stats.solver, "slsqp");
  EXPECT_GT(automatic.stats.attempts, sqp.stats.attempts);
  EXPECT_GT(automatic.stats.n_eval, sqp.stats.n_eval);  // the sqp's work is counted too
  ASSERT_FALSE(automatic.notes.empty());
  EXPECT_EQ(automatic.notes.back(), "solver auto: sqp found no plan (" + sqp.failure_reason + "); planned with slsqp");
  // The plan is SLSQP's own: the same as an explicit slsqp's.
  PlanOptions slsqp_only = o;
  slsqp_only.solver.solver = Solver::kSlsqp;
  EXPECT_EQ(plan(problem, slsqp_only).z, automatic.z);
}

}  // namespace
}  // namespace knotspan
