// The tightening rule of the re-solve after a miss between samples (refinement.hpp): only slight misses are
// repaired, the new limits lie inside the miss by more than the acceptance slack, and worse misses tighten
// more.
#include <gtest/gtest.h>

#include "planner/solve/refinement.hpp"
#include "planner/solve/sqp_callback.hpp"

namespace knotspan {
namespace {

const DriverPolicy& policy = kDriverPolicy;

WorstConstraint row_over(double value) {
  WorstConstraint w;
  w.name = "torque[elbow_joint]";
  w.value = value;
  return w;
}

WorstConstraint clearance_of(double metres) {
  WorstConstraint w;
  w.name = "collision[wrist_3]";
  w.value = metres;
  w.is_clearance = true;
  return w;
}

TEST(Refinement, ARowOverItsLimitTightensTheScaleBeyondTheMissAndTheAcceptanceSlack) {
  const ProblemOptions base;
  double previous = base.solver_limit_scale;
  for (double miss : {1e-4, 0.005, 0.02, 0.049}) {
    const std::optional<ProblemOptions> tight = tightened_options(base, row_over(miss), policy);
    ASSERT_TRUE(tight) << miss;
    // A row may end at its solver limit plus the acceptance slack: that must still be below where it
    // missed (the old scale less the overshoot), or the re-solve lands where it was.
    EXPECT_LT(tight->solver_limit_scale * (1.0 + kAcceptNormalised), base.solver_limit_scale * (1.0 - miss))
        << miss;
    EXPECT_LT(tight->solver_limit_scale, previous) << "a worse miss tightens more: " << miss;
    previous = tight->solver_limit_scale;
    EXPECT_EQ(tight->solver_clearance_margin_m, base.solver_clearance_margin_m);
  }
}

TEST(Refinement, OnlySlightMissesAreRepairedAndTheScaleHasAFloor) {
  const ProblemOptions base;
  EXPECT_FALSE(tightened_options(base, row_over(0.0), policy));  // no miss
  EXPECT_FALSE(tightened_options(base, row_over(-0.01), policy));
  EXPECT_FALSE(tightened_options(base, row_over(policy.refine_max_overshoot), policy));
  EXPECT_FALSE(tightened_options(base, clearance_of(-policy.refine_max_penetration_m), policy));
  ProblemOptions low;
  low.solver_limit_scale = 0.51;
  const std::optional<ProblemOptions> tight = tightened_options(low, row_over(0.04), policy);
  ASSERT_TRUE(tight);
  EXPECT_EQ(tight->solver_limit_scale, policy.refine_min_limit_scale);
}

TEST(Refinement, AClearanceMissGrowsTheMarginByTwiceTheDeficitAndMore) {
  ProblemOptions base;
  base.safety_margin_m = 0.01;
  for (double clearance : {0.009, 0.0, -0.003, -0.049}) {
    const std::optional<ProblemOptions> tight = tightened_options(base, clearance_of(clearance), policy);
    ASSERT_TRUE(tight) << clearance;
    const double deficit = base.safety_margin_m - clearance;
    const double grown = tight->solver_clearance_margin_m - base.solver_clearance_margin_m;
    EXPECT_GT(grown, 2.0 * deficit + kAcceptClearance_m) << clearance;
    EXPECT_LT(grown, 2.0 * deficit + kAcceptClearance_m + 0.001) << clearance;
    EXPECT_EQ(tight->solver_limit_scale, base.solver_limit_scale);
  }
  // Worst clearance above the requirement (the miss is elsewhere in time): the margin still grows by more
  // than the acceptance slack.
  const std::optional<ProblemOptions> tight = tightened_options(base, clearance_of(0.02), policy);
  ASSERT_TRUE(tight);
  EXPECT_GT(tight->solver_clearance_margin_m - base.solver_clearance_margin_m, kAcceptClearance_m);
}

}  // namespace
}  // namespace knotspan
