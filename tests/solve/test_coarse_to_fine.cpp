// Coarse to fine (coarse_to_fine.hpp): the level rule, the refit (exact in its own basis, close across bases,
// the ends pinned), and plans through a coarse level: the fine problem's, no longer than the direct solve's,
// and the direct solve where the coarse level fails, with every solve's work counted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "planner/solve/coarse_to_fine.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

ProblemOptions with_control(int K) {
  ProblemOptions o;
  o.num_control = K;
  return o;
}

// A wiggly z for `p`: the straight line with every mutable control point moved by up to 0.3 rad.
std::vector<double> wiggly(const TrajectoryProblem& p, double T, unsigned seed) {
  std::vector<double> z = straight_line_guess(p, T);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int i = 0; i < p.t_index(); ++i) z[static_cast<std::size_t>(i)] += u(rng);
  return z;
}

bool has_note(const Plan& p, const std::string& text) {
  return std::any_of(p.notes.begin(), p.notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

TEST(CoarseToFine, LevelsHalveKDownToTheCoarseCountAndOnlyWhereThatSavesWork) {
  EXPECT_EQ(coarser_control(16, 16), 0);
  EXPECT_EQ(coarser_control(19, 16), 0);  // below 1.25 x 16
  EXPECT_EQ(coarser_control(20, 16), 16);
  EXPECT_EQ(coarser_control(32, 16), 16);
  EXPECT_EQ(coarser_control(48, 16), 24);
  EXPECT_EQ(coarser_control(64, 16), 32);
  EXPECT_EQ(coarser_control(64, 0), 0);  // off
  EXPECT_EQ(coarser_control(40, 12), 20);
}

TEST(CoarseToFine, RefitInItsOwnBasisGivesBackTheSameZ) {
  const TrajectoryProblem p = test::kitchen_problem(9);
  const std::vector<double> z = wiggly(p, 2.3, 1);
  const std::vector<double> back = refit_guess(p, p.trajectory(z.data()));
  ASSERT_EQ(back.size(), z.size());
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(back[i], z[i], 1e-9) << i;
}

TEST(CoarseToFine, RefitToMoreControlPointsFollowsThePathAndKeepsTheEnds) {
  const TrajectoryProblem coarse = test::kitchen_problem(9), fine = test::kitchen_problem(9, with_control(32));
  const std::vector<double> zc = wiggly(coarse, 2.3, 2);
  const SplineTrajectory a = coarse.trajectory(zc.data());
  const std::vector<double> zf = refit_guess(fine, a);
  const SplineTrajectory b = fine.trajectory(zf.data());
  EXPECT_EQ(b.control.rows(), 32);
  EXPECT_EQ(b.duration, a.duration);
  double worst = 0.0, size = 0.0;
  const int dof = coarse.dof();
  Eigen::VectorXd qa(dof), qb(dof), va(dof), vb(dof), aa(dof), ab(dof);
  for (int i = 0; i <= 1000; ++i) {
    const double t = a.duration * i / 1000.0;
    a.evaluate(t, qa.data(), nullptr, nullptr);
    b.evaluate(t, qb.data(), nullptr, nullptr);
    worst = std::max(worst, (qa - qb).cwiseAbs().maxCoeff());
    size = std::max(size, (qa - coarse.start().q).cwiseAbs().maxCoeff());
  }
  // Measured 1.9e-4 rad on a path whose joints move up to 4.4 rad: the coarse spline is not in the fine
  // space (11 and 27 uniform spans share no interior knot), but close to it.
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(size, 0.5);  // a real motion, not a trivial fit
  for (const double t : {0.0, a.duration}) {
    a.evaluate(t, qa.data(), va.data(), aa.data());
    b.evaluate(t, qb.data(), vb.data(), ab.data());
    EXPECT_LT((qa - qb).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_LT((va - vb).cwiseAbs().maxCoeff(), 1e-9) << t;
    EXPECT_LT((aa - ab).cwiseAbs().maxCoeff(), 1e-8) << t;
  }
}

TEST(CoarseToFine, APlanThroughTheCoarseLevelIsTheFineProblemsAndNoLongerThanTheDirectOne) {
  const TrajectoryProblem fine = test::kitchen_problem(9, with_control(32));
  PlanOptions o;
  o.solver.solver = Solver::kSqp;
  const Plan staged = plan(fine, o);
  o.coarse_control = 0;
  const Plan direct = plan(fine, o);
  ASSERT_TRUE(staged.success) << staged.failure_reason;
  ASSERT_TRUE(direct.success) << direct.failure_reason;
  EXPECT_EQ(staged.trajectory.control.rows(), 32);
  EXPECT_EQ(static_cast<int>(staged.z.size()), fine.num_z());
  EXPECT_TRUE(has_note(staged, "solved with K = 16 first")) << "the report says how it was planned";
  EXPECT_FALSE(has_note(direct, "coarse to fine"));
  // The fine solve continues from the coarse optimum, so it cannot stop far above the direct one (measured:
  // 2.2252 s staged, 2.2260 s direct).
  EXPECT_LT(staged.trajectory.duration, 1.002 * direct.trajectory.duration);
  // The coarse solve's evaluations are counted, and so are its SQP iterations.
  EXPECT_GT(staged.stats.n_eval, 30);
  EXPECT_GT(staged.stats.sqp_iterations, staged.stats.n_eval / 3);
}

TEST(CoarseToFine, SlsqpAndFewControlPointsAreSolvedDirectly) {
  PlanOptions o;
  o.solver.solver = Solver::kSqp;
  const Plan k16 = plan(test::kitchen_problem(3), o);
  ASSERT_TRUE(k16.success) << k16.failure_reason;
  EXPECT_FALSE(has_note(k16, "coarse to fine"));
  o.solver.solver = Solver::kSlsqp;
  o.solver.max_evaluations = 60;  // SLSQP at K = 24 is slow; the note is what is tested
  const Plan slsqp = plan(test::kitchen_problem(3, with_control(24)), o);
  EXPECT_FALSE(has_note(slsqp, "coarse to fine"));
}

TEST(CoarseToFine, WhereTheCoarseLevelFailsTheFineProblemIsSolvedDirectlyAndAllWorkIsCounted) {
  const TrajectoryProblem fine = test::kitchen_problem(9, with_control(32));
  SolverOptions s;
  s.solver = Solver::kSqp;
  s.max_evaluations = 4;  // no level converges in 4 evaluations
  int levels_asked = 0;
  const LevelGuess guess = [&](const TrajectoryProblem& level) {
    ++levels_asked;
    return straight_line_guess(level, duration_estimate(level));
  };
  const Plan p = solve_coarse_to_fine(fine, s, 16, guess);
  EXPECT_EQ(levels_asked, 2);  // the coarse level, then the fine one directly
  EXPECT_FALSE(p.success);
  EXPECT_EQ(p.trajectory.control.rows(), 32) << "the plan returned is the fine problem's";
  EXPECT_EQ(static_cast<int>(p.z.size()), fine.num_z());
  EXPECT_TRUE(has_note(p, "coarse to fine: K = 16 found no plan")) << (p.notes.empty() ? "" : p.notes.back());
  EXPECT_TRUE(has_note(p, "solved directly"));
  EXPECT_GT(p.stats.n_eval, s.max_evaluations) << "both solves' evaluations";
}

}  // namespace
}  // namespace knotspan
