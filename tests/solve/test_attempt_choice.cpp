// plan()'s choice among attempts (attempt_choice.hpp), on synthetic attempts: attempt order decides, a
// success far above the estimate does not end the search, failures never displace a success, and the work
// of every attempt is counted.
#include <gtest/gtest.h>

#include "planner/solve/attempt_choice.hpp"

namespace knotspan {
namespace {

Plan attempt(bool success, double duration, long n_eval) {
  Plan p;
  p.success = success;
  p.trajectory.duration = duration;
  p.stats.n_eval = n_eval;
  p.stats.attempts = 1;
  p.stats.constraint_s = 0.5;
  p.stats.gradient_s = 0.25;
  return p;
}

TEST(AttemptChoice, TheFirstGoodSuccessWinsEvenWhenALaterOneIsShorter) {
  AttemptChoice choice(2.0);
  choice.offer(attempt(false, 0.5, 10));
  EXPECT_FALSE(choice.decided());
  choice.offer(attempt(true, 1.5, 20));
  EXPECT_TRUE(choice.decided());
  choice.offer(attempt(true, 1.0, 40));  // finished in parallel after the winner
  const Plan p = choice.take(3.0);
  EXPECT_TRUE(p.success);
  EXPECT_DOUBLE_EQ(p.trajectory.duration, 1.5);
  EXPECT_EQ(p.stats.n_eval, 70);
  EXPECT_EQ(p.stats.attempts, 3);
  EXPECT_DOUBLE_EQ(p.stats.constraint_s, 1.5);
  EXPECT_DOUBLE_EQ(p.stats.compute_s, 3.0);
  EXPECT_DOUBLE_EQ(p.stats.solver_s, 3.0 - 1.5 - 0.75);
}

TEST(AttemptChoice, ASuccessFarAboveTheEstimateKeepsTheSearchGoingForTheShortest) {
  AttemptChoice choice(2.0);
  choice.offer(attempt(true, 3.0, 10));  // a detour
  EXPECT_FALSE(choice.decided());
  choice.offer(attempt(true, 3.5, 10));   // longer: let go
  choice.offer(attempt(false, 1.0, 10));  // a failure never displaces a success
  EXPECT_FALSE(choice.decided());
  choice.offer(attempt(true, 2.5, 10));  // shorter but still not good enough
  EXPECT_FALSE(choice.decided());
  const Plan p = choice.take(1.0);
  EXPECT_TRUE(p.success);
  EXPECT_DOUBLE_EQ(p.trajectory.duration, 2.5);
  EXPECT_EQ(p.stats.n_eval, 40);
  EXPECT_EQ(p.stats.attempts, 4);
}

TEST(AttemptChoice, WithoutASuccessTheLatestFailureIsReported) {
  AttemptChoice choice(2.0);
  choice.offer(attempt(false, 1.0, 10));
  choice.offer(attempt(false, 0.5, 20));
  const Plan p = choice.take(1.0);
  EXPECT_FALSE(p.success);
  EXPECT_DOUBLE_EQ(p.trajectory.duration, 0.5);
  EXPECT_EQ(p.stats.n_eval, 30);
  EXPECT_EQ(p.stats.attempts, 2);
}

TEST(AttemptChoice, TheResultDoesNotDependOnHowManyAttemptsFinishedAfterTheWinner) {
  // Sequentially the search stops at the winner; with threads its batch-mates are offered too.
  AttemptChoice sequential(2.0), batched(2.0);
  for (AttemptChoice* c : {&sequential, &batched}) {
    c->offer(attempt(false, 1.0, 10));
    c->offer(attempt(true, 1.8, 10));
  }
  batched.offer(attempt(true, 1.2, 10));
  batched.offer(attempt(false, 0.9, 10));
  const Plan a = sequential.take(1.0), b = batched.take(1.0);
  EXPECT_EQ(a.success, b.success);
  EXPECT_DOUBLE_EQ(a.trajectory.duration, b.trajectory.duration);
  EXPECT_EQ(a.stats.attempts, 2);
  EXPECT_EQ(b.stats.attempts, 4);  // only the work differs
}

}  // namespace
}  // namespace knotspan
