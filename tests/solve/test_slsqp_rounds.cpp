// The pieces of the SLSQP round driver (slsqp_rounds.hpp): when a round counts as progress, when the rounds
// stop, the order of the candidate points and the choice among them on a kitchen task.
#include <gtest/gtest.h>

#include "planner/solve/planner.hpp"
#include "planner/solve/slsqp_rounds.hpp"
#include "planner/solve/solver_bounds.hpp"
#include "support/kitchen.hpp"

namespace knotspan {
namespace {

const DriverPolicy& policy = kDriverPolicy;

TEST(SlsqpRounds, AFeasibleRoundThatDoesNotShortenTStopsTheRun) {
  RoundProgress progress;
  EXPECT_TRUE(judge_round(progress, 1.0, 5e-4, policy));  // first feasible round: progress
  EXPECT_FALSE(stalled(progress, true, policy));
  EXPECT_TRUE(judge_round(progress, 0.99, -1e-3, policy));  // 1% shorter: progress
  EXPECT_FALSE(stalled(progress, true, policy));
  EXPECT_TRUE(judge_round(progress, 0.99 * (1.0 - 0.5e-4), 0.0, policy));  // less than 1e-4 shorter
  EXPECT_TRUE(stalled(progress, true, policy));
}

TEST(SlsqpRounds, InfeasibleRoundsGetASecondChanceAndMustCutTheViolationByATenth) {
  RoundProgress progress;
  EXPECT_FALSE(judge_round(progress, 1.0, 1.0, policy));
  EXPECT_EQ(progress.stalls, 0);
  EXPECT_FALSE(judge_round(progress, 1.0, 0.95, policy));  // 5% less: no progress
  EXPECT_EQ(progress.stalls, 1);
  EXPECT_FALSE(stalled(progress, false, policy));
  EXPECT_FALSE(judge_round(progress, 1.0, 0.8, policy));  // 16% less: progress
  EXPECT_EQ(progress.stalls, 0);
  judge_round(progress, 1.0, 0.79, policy);
  judge_round(progress, 1.0, 0.78, policy);
  EXPECT_TRUE(stalled(progress, false, policy));
  // Reaching the round tolerance is progress whatever T does.
  EXPECT_TRUE(judge_round(progress, 2.0, policy.round_feasible_tolerance, policy));
  EXPECT_EQ(progress.stalls, 0);
}

TEST(SlsqpRounds, CandidatesAreOrderedByDurationWithoutDuplicatesOfTheEndPoint) {
  const int t = 2;
  const std::vector<double> end{0.0, 0.0, 1.0}, acceptable{1.0, 0.0, 0.9}, feasible{2.0, 0.0, 1.0}, none;
  std::vector<const std::vector<double>*> c = candidate_order(end, acceptable, feasible, t, false);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0], &acceptable);
  EXPECT_EQ(c[1], &end);  // ties keep the end point first
  EXPECT_EQ(c[2], &feasible);
  const std::vector<double> same = end;
  c = candidate_order(end, same, none, t, false);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0], &end);
  // The plain protocol judges NLopt's answer only.
  c = candidate_order(end, acceptable, feasible, t, true);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0], &end);
}

class CandidateChoice : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new TrajectoryProblem(test::kitchen_problem(11));
    PlanOptions slsqp;
    slsqp.solver.solver = Solver::kSlsqp;
    plan_ = new Plan(plan(*problem_, slsqp));
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete problem_;
  }
  // The plan's shape played back `factor` times as fast.
  static std::vector<double> faster(double factor) {
    std::vector<double> z = plan_->z;
    z[problem_->t_index()] /= factor;
    return z;
  }
  static TrajectoryProblem* problem_;
  static Plan* plan_;
};
TrajectoryProblem* CandidateChoice::problem_ = nullptr;
Plan* CandidateChoice::plan_ = nullptr;

TEST_F(CandidateChoice, AClearlyLongerPassingPointIsOnlyTheFallback) {
  ASSERT_TRUE(plan_->success) << plan_->failure_reason;
  const int t = problem_->t_index();
  const std::vector<double> end = faster(1.25), none;  // 25% faster: over the dynamic limits
  const SolveOutcome out =
      choose_candidate(*problem_, candidate_order(end, plan_->z, none, t, false), end, policy);
  EXPECT_FALSE(out.end.success);
  EXPECT_EQ(out.end.z, end);
  EXPECT_GT(out.end.check.max_violation, 0.0);
  ASSERT_TRUE(out.has_fallback);
  EXPECT_TRUE(out.fallback.success);
  EXPECT_EQ(out.fallback.z, plan_->z);
  EXPECT_DOUBLE_EQ(out.fallback.trajectory.duration, plan_->trajectory.duration);
  EXPECT_GT(out.fallback.z[t], policy.fallback_slack * end[t]);
}

TEST_F(CandidateChoice, APassingPointWithinTheSlackIsThePlan) {
  const int t = problem_->t_index();
  const std::vector<double> end = faster(1.01), none;
  const SolveOutcome out =
      choose_candidate(*problem_, candidate_order(end, plan_->z, none, t, false), end, policy);
  ASSERT_TRUE(out.end.success);
  EXPECT_FALSE(out.has_fallback);
  EXPECT_LE(out.end.z[t], policy.fallback_slack * end[t]);
  EXPECT_TRUE(out.end.check.success);
}

TEST_F(CandidateChoice, WithNoPassingPointTheEndPointIsReportedWithItsMiss) {
  const int t = problem_->t_index();
  const std::vector<double> end = faster(1.25), other = faster(1.3), none;
  const SolveOutcome out =
      choose_candidate(*problem_, candidate_order(end, other, none, t, false), end, policy);
  EXPECT_FALSE(out.end.success);
  EXPECT_FALSE(out.has_fallback);
  EXPECT_EQ(out.end.z, end);
  EXPECT_FALSE(out.end.check.worst.name.empty());
}

TEST(SolverBounds, BoundEveryMutableControlPointByTheSolverLimitsAndTByTheDurationRange) {
  const TrajectoryProblem p = test::kitchen_problem(0);
  SolverOptions o;
  const SolverBounds b = solver_bounds(p, o, true);
  ASSERT_EQ(static_cast<int>(b.lower.size()), p.num_z());
  for (int j = 0; j < p.dof(); ++j)
    for (int k : p.mutable_controls()) {
      EXPECT_EQ(b.lower[p.z_index(j, k)], p.solver_limits().q_lower[j]);
      EXPECT_EQ(b.upper[p.z_index(j, k)], p.solver_limits().q_upper[j]);
      EXPECT_LT(b.lower[p.z_index(j, k)], b.upper[p.z_index(j, k)]);
    }
  EXPECT_EQ(b.lower[p.t_index()], o.min_duration_s);
  EXPECT_EQ(b.upper[p.t_index()], o.max_duration_s);
  const SolverBounds free = solver_bounds(p, o, false);
  for (int i = 0; i < p.t_index(); ++i) {
    EXPECT_TRUE(std::isinf(free.lower[i]) && free.lower[i] < 0.0);
    EXPECT_TRUE(std::isinf(free.upper[i]) && free.upper[i] > 0.0);
  }
  EXPECT_EQ(free.lower[p.t_index()], o.min_duration_s);
}

}  // namespace
}  // namespace knotspan
