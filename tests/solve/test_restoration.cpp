// The sqp's restoration (planner/solve/restoration.hpp, ipopt_feasibility.hpp): from a random guess the sqp
// cannot solve, IPOPT's point meets every row, the sqp solves from it, the notes say so, and the option is
// obeyed or rejected.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "planner/solve/initial_guess.hpp"
#include "planner/solve/ipopt_feasibility.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/sqp_nlp.hpp"
#include "planner/util/errors.hpp"
#include "support/kitchen.hpp"
#include "support/plan_notes.hpp"

namespace knotspan {
namespace {

// Kitchen task 42 (start5 -> goal2) from this paper guess: the sqp's elastic steps end at a local minimum of
// the violation (INFEASIBLE_QP), the forearm inside the counter in the last knot span.
constexpr int kTask = 42;
constexpr std::uint64_t kStuckSeed = 5667822086771387861ULL;

PlanOptions paper_sqp(std::uint64_t seed, Restoration r) {
  PlanOptions o;
  o.solver.solver = Solver::kSqp;
  o.guess = GuessMode::kPaper;
  o.seed = seed;
  o.restoration = r;
  return o;
}

using test::noted;

TEST(Restoration, IpoptFromAStuckGuessReachesAPointThatMeetsEverySamplesRow) {
  const TrajectoryProblem problem = test::kitchen_problem(kTask);
  const std::vector<double> guess = paper_guess(problem, kStuckSeed);
  const SolverOptions o;
  const FeasibilitySearch f = find_feasible_point(problem, o, guess, 1000);
  ASSERT_TRUE(f.found) << f.status;
  EXPECT_EQ(f.status, "FOUND");
  EXPECT_GT(f.iterations, 0);
  EXPECT_GE(f.evaluations, f.iterations);
  // Checked independently of the search: every sample's row of the sqp's NLP within its tolerance, and the
  // point inside the bounds.
  KnotspanNlp nlp(problem, o);
  const Eigen::VectorXd z = Eigen::Map<const Eigen::VectorXd>(f.z.data(), static_cast<Eigen::Index>(f.z.size()));
  Eigen::VectorXd g;
  nlp.values(z, g);
  EXPECT_LE((g - nlp.tolerances()).maxCoeff(), 0.0);
  EXPECT_TRUE((z.array() >= nlp.lower().array()).all() && (z.array() <= nlp.upper().array()).all());
  // The guess itself does not (else there was nothing to restore).
  const Eigen::VectorXd z0 = Eigen::Map<const Eigen::VectorXd>(guess.data(), static_cast<Eigen::Index>(guess.size()));
  nlp.values(z0.cwiseMax(nlp.lower()).cwiseMin(nlp.upper()), g);
  EXPECT_GT((g - nlp.tolerances()).maxCoeff(), 0.0);
}

TEST(Restoration, AFeasibleStartIsReturnedAtOnce) {
  // The first kitchen task whose straight line, timed slow, meets every row (checked here, not assumed): the
  // search stops at its first evaluation, at the start pushed inside the bounds.
  for (int task = 0; task < 64; ++task) {
    const TrajectoryProblem problem = test::kitchen_problem(task);
    const std::vector<double> z = straight_line_guess(problem, 10.0);
    KnotspanNlp nlp(problem, SolverOptions{});
    Eigen::VectorXd g;
    nlp.values(Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size())), g);
    if ((g - nlp.tolerances()).maxCoeff() > -1e-3) continue;  // not clearly inside every row
    const FeasibilitySearch f = find_feasible_point(problem, SolverOptions{}, z, 1000);
    ASSERT_TRUE(f.found) << "task " << task << ": " << f.status;
    EXPECT_EQ(f.evaluations, 1) << "task " << task;
    for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(f.z[i], z[i], 0.05) << "task " << task << ", z " << i;
    return;
  }
  FAIL() << "no kitchen task's straight line meets every row";
}

TEST(Restoration, TheSqpSolvesFromTheRestoredPointAndTheNotesSaySo) {
  const TrajectoryProblem problem = test::kitchen_problem(kTask);
  const Plan without = plan(problem, paper_sqp(kStuckSeed, Restoration::kNone));
  ASSERT_FALSE(without.success);
  EXPECT_EQ(without.stats.solver_status, "INFEASIBLE_QP");
  for (const std::string& n : without.notes) EXPECT_EQ(n.find("restoration"), std::string::npos) << n;

  const Plan p = plan(problem, paper_sqp(kStuckSeed, Restoration::kAuto));
  ASSERT_TRUE(p.success) << p.failure_reason;
  EXPECT_TRUE(noted(p, "restoration: the sqp found no plan from its guess (INFEASIBLE_QP)",
                    "met every row after"));
  EXPECT_GE(p.check.min_clearance_m, 0.0);
  EXPECT_LT(p.trajectory.duration, 5.0);  // time-optimal from there (2.33 s), not IPOPT's slow point
  EXPECT_GT(p.stats.n_eval, without.stats.n_eval);  // the first solve's work is counted too
  EXPECT_EQ(p.stats.solver, "sqp");

  const Plan explicit_ipopt = plan(problem, paper_sqp(kStuckSeed, Restoration::kIpopt));
  EXPECT_EQ(explicit_ipopt.z, p.z);  // the same restoration, and deterministic
}

TEST(Restoration, ASearchThatFindsNoPointLeavesTheFailedPlanAndSaysWhy) {
  // Kitchen task 2 from this guess: IPOPT's 1000 iterations end inside the counter too (in a Release build;
  // a sanitizer build reaches the 20 s solve time limit first, and says so).
  const Plan p = plan(test::kitchen_problem(2), paper_sqp(9779311590306539827ULL, Restoration::kAuto));
  ASSERT_FALSE(p.success);
  EXPECT_TRUE(noted(p, "IPOPT from that guess reached no point that meets every row (IPOPT iteration limit, 1000 ",
                    "iterations") ||
              noted(p, "IPOPT from that guess reached no point that meets every row (time limit, ", "iterations"))
      << ::testing::PrintToString(p.notes);
  EXPECT_NE(p.failure_reason.find("counter_body"), std::string::npos) << p.failure_reason;
}

TEST(Restoration, StaysWithinTheTimeLimit) {
  PlanOptions o = paper_sqp(9779311590306539827ULL, Restoration::kAuto);
  o.time_limit_s = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const Plan p = plan(test::kitchen_problem(2), o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(p.success);
  EXPECT_LT(wall, 1.5);  // one IPOPT iteration or evaluation past the limit at most
}

TEST(Restoration, OnlyTheSqpWithASingleGuessIsRestoredAndAnExplicitIpoptElsewhereIsRejected) {
  EXPECT_TRUE(restoration_applies(Solver::kSqp, GuessMode::kPaper, false));
  EXPECT_FALSE(restoration_applies(Solver::kSqp, GuessMode::kPaper, true));
  EXPECT_FALSE(restoration_applies(Solver::kSqp, GuessMode::kDefault, false));
  EXPECT_FALSE(restoration_applies(Solver::kSlsqp, GuessMode::kPaper, false));
  EXPECT_EQ(parse_restoration("auto"), Restoration::kAuto);
  EXPECT_EQ(parse_restoration("ipopt"), Restoration::kIpopt);
  EXPECT_EQ(parse_restoration("none"), Restoration::kNone);
  EXPECT_THROW(parse_restoration("IPOPT"), InputError);
  const TrajectoryProblem problem = test::kitchen_problem(0);
  for (auto [solver, guess] : {std::pair{Solver::kSqp, GuessMode::kDefault}, std::pair{Solver::kAuto, GuessMode::kPaper},
                               std::pair{Solver::kSlsqp, GuessMode::kPaper}}) {
    PlanOptions o;
    o.solver.solver = solver;
    o.guess = guess;
    o.restoration = Restoration::kIpopt;
    try {
      plan(problem, o);
      ADD_FAILURE() << "accepted ipopt with " << solver_name(solver);
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("restoration"), std::string::npos) << e.what();
    }
  }
}

TEST(Restoration, ConcurrentRestorationsGiveTheSerialResult) {
  // Debian's IPOPT runs the sequential MUMPS, which is not re-entrant: the calls are serialised.
  const TrajectoryProblem problem = test::kitchen_problem(kTask);
  const std::vector<double> guess = paper_guess(problem, kStuckSeed);
  const FeasibilitySearch serial = find_feasible_point(problem, SolverOptions{}, guess, 1000);
  FeasibilitySearch a, b;
  std::thread ta([&] { a = find_feasible_point(problem, SolverOptions{}, guess, 1000); });
  std::thread tb([&] { b = find_feasible_point(problem, SolverOptions{}, guess, 1000); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.z, serial.z);
  EXPECT_EQ(b.z, serial.z);
  EXPECT_EQ(a.iterations, serial.iterations);
}

}  // namespace
}  // namespace knotspan
