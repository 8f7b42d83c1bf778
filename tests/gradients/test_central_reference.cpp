// Every strategy's Jacobian against a Richardson-extrapolated central-difference reference
// (central_difference.hpp), entry by entry, at the paper's random points, near-line points and moving
// boundary states (gradient_points.hpp).
//
// Thresholds on |J - J_ref| / max(|J_ref|, row_scale):
//   analytic          1e-6 (exact up to rounding; measured worst ~3e-8), except the capsule-box penetration
//                     rows (see AnalyticPenetrationRows below);
//   spdup2, spdup3    1e-4 (hybrid: forward differences with h = 1e-7 on q, qd, qdd; measured worst ~5e-5);
//   baseline, spdup1  1e-6 (central differences, h = cbrt(eps) max(1, |z_i|): truncation h^2 |g'''| / 6 and
//                     rounding eps |g| / h are both ~1e-10 of the row scale). With the forward differences
//                     they used before (h = 1e-7), h/2 |g''| alone reached ~4e-5 on TCP-speed rows.
//
// What the test is sensitive to: a relative error of 1e-4 (0.01 %) in any entry of the analytic TCP-speed
// rows (or torque, or distance rows) that is larger than 1 % of its row's largest entry is 100 x the analytic
// threshold, and fails AnalyticMatchesTheReference. A 1e-3 relative error in the hybrid rows fails the spdup2
// / spdup3 checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "gradients/central_difference.hpp"
#include "gradients/gradient_points.hpp"
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {
namespace {

using test::ReferenceJacobian;

// Excluded (non-differentiable or unresolved) entries may be at most this fraction of all entries; measured
// at most ~3e-4.
constexpr double kMaxExcludedFraction = 2e-3;

std::string sci(double x) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << x;
  return os.str();
}

struct StrategyResult {
  std::vector<double> values, jac;
  std::unique_ptr<ConstraintFunction> fn;
};

StrategyResult run(Method m, const TrajectoryProblem& p, const std::vector<double>& z) {
  StrategyResult out;
  out.fn = make_constraint_function(m, p, p.solver_limits());
  out.values.resize(out.fn->num_rows());
  out.jac.resize(static_cast<std::size_t>(out.fn->num_rows()) * p.num_z());
  out.fn->evaluate(z.data(), out.values.data(), out.jac.data());
  return out;
}

// Whether row r of sample i is a capsule-box distance with the capsule's segment touching or inside the box:
// there the value is minus the least separating translation (distance.hpp), see AnalyticPenetrationRows.
bool box_penetration(const TrajectoryProblem& p, const Evaluation& at, int i, int r) {
  const RowLayout& L = p.layout();
  if (row_family(L, r) != RowFamily::kCollision) return false;
  const int e = r - L.external(0);
  const NearestObstacle& n = at.values[i].external[e];
  if (n.obstacle < 0 || p.scene().obstacles[n.obstacle].kind != ObstacleKind::kBox) return false;
  return n.distance <= -p.robot().shapes[p.robot().external_shapes[e]].radius;
}

class CentralReferenceTest : public ::testing::TestWithParam<test::GradientPoint> {
 protected:
  void SetUp() override {
    const test::GradientPoint& point = GetParam();
    problem_ = std::make_unique<TrajectoryProblem>(
        test::gradient_problem(point.task, point.moving_boundary, point.tool, point.box_tool, point.jerk));
    z_ = point.z(*problem_);
    ref_ = test::central_reference(*problem_, problem_->solver_limits(), z_);
  }

  struct Comparison {
    double worst = 0.0;
    int compared = 0, excluded = 0, failed = 0, over_1e6 = 0;
  };

  // Compares every row of `m` with the reference row of the sample it stands for. `allowed(ref_row, col,
  // rel_threshold)` gives the allowed absolute error; `skip_row(sample, row)` removes whole rows (counted
  // apart by the caller).
  template <typename Allowed, typename SkipRow>
  Comparison compare(Method m, double threshold, Allowed allowed, SkipRow skip_row) {
    const TrajectoryProblem& p = *problem_;
    const int R = p.rows_per_sample(), nz = p.num_z();
    StrategyResult s = run(m, p, z_);
    Comparison out;
    for (int row = 0; row < s.fn->num_rows(); ++row) {
      int sample = 0, r = 0;
      s.fn->locate(row, sample, r);
      const int ref_row = sample * R + r;
      // Same values as the reference's evaluation: the row stands for that sample's row.
      EXPECT_EQ(s.values[row], ref_.at.g(r, sample)) << method_name(m) << " row " << row;
      if (skip_row(sample, r)) continue;
      for (int c = 0; c < nz; ++c) {
        const std::size_t at = ref_.index(ref_row, c);
        if (ref_.kink[at] != test::kSmooth) {
          ++out.excluded;
          continue;
        }
        ++out.compared;
        const double value = s.jac[static_cast<std::size_t>(row) * nz + c];
        const double err = std::abs(value - ref_.jac[at]);
        const double rel = test::relative_error(ref_, ref_row, c, value);
        out.worst = std::max(out.worst, rel);
        out.over_1e6 += rel > 1e-6;
        if (err > allowed(ref_row, c, threshold) && ++out.failed <= 10)
          ADD_FAILURE() << method_name(m) << " " << p.row_name(r) << " sample " << sample << " col " << c
                        << ": " << value << " vs reference " << ref_.jac[at] << " (relative error " << rel
                        << ", row scale " << ref_.row_scale[ref_row] << ")";
      }
    }
    EXPECT_EQ(out.failed, 0) << method_name(m);
    // Excluding entries must not be what makes the comparison pass.
    EXPECT_LE(out.excluded, kMaxExcludedFraction * (out.compared + out.excluded)) << method_name(m);
    RecordProperty(std::string(method_name(m)) + "_worst_relative_error", sci(out.worst));
    RecordProperty(std::string(method_name(m)) + "_excluded", out.excluded);
    return out;
  }

  double relative_allowance(int ref_row, int col, double threshold) const {
    return threshold * std::max(std::abs(ref_.jac[ref_.index(ref_row, col)]), ref_.row_scale[ref_row]);
  }

  std::unique_ptr<TrajectoryProblem> problem_;
  std::vector<double> z_;
  ReferenceJacobian ref_;
};

TEST_P(CentralReferenceTest, ReferenceCoversRealEntriesAndFewAreExcluded) {
  int nonzero = 0, sign = 0, choice = 0, unresolved = 0;
  for (std::size_t i = 0; i < ref_.jac.size(); ++i) {
    nonzero += ref_.jac[i] != 0.0 && ref_.kink[i] == test::kSmooth;
    sign += (ref_.kink[i] & test::kSignSwitch) != 0;
    choice += (ref_.kink[i] & test::kChoiceSwitch) != 0;
    unresolved += (ref_.kink[i] & test::kUnresolved) != 0;
  }
  RecordProperty("excluded_sign_switch", sign);
  RecordProperty("excluded_choice_switch", choice);
  RecordProperty("excluded_unresolved", unresolved);
  // Of 110 x 33 x 61 entries ~1/3 are structurally non-zero (local support, joint separability); jerk rows
  // (one joint's p + 1 control points and T each) add almost only zeros.
  const RowLayout& L = problem_->layout();
  const double coupled_share = static_cast<double>(L.rows() - L.n_jerk) / L.rows();
  EXPECT_GT(nonzero, static_cast<int>(coupled_share * ref_.jac.size() / 5));
  EXPECT_LE(sign + choice + unresolved, kMaxExcludedFraction * ref_.jac.size());
  if (GetParam().moving_boundary) {
    // The boundary control points move with T, so dC/dT is part of every T derivative near the ends.
    EXPECT_GT(ref_.at.dC_dT.cwiseAbs().maxCoeff(), 1e-3);
  }
}

TEST_P(CentralReferenceTest, AnalyticMatchesTheReference) {
  compare(
      Method::kAnalytic, 1e-6, [&](int r, int c, double t) { return relative_allowance(r, c, t); },
      [](int, int) { return false; });
}

TEST_P(CentralReferenceTest, HybridStrategiesMatchTheReferenceToTheirFiniteDifferenceError) {
  for (Method m : {Method::kSpdup2, Method::kSpdup3})
    compare(
        m, 1e-4, [&](int r, int c, double t) { return relative_allowance(r, c, t); },
        [](int, int) { return false; });
}

TEST_P(CentralReferenceTest, BaselineAndSpdup1MatchTheReferenceTo1e6) {
  for (Method m : {Method::kBaseline, Method::kSpdup1}) {
    const Comparison c = compare(
        m, 1e-6, [&](int r, int col, double t) { return relative_allowance(r, col, t); },
        [](int, int) { return false; });
    EXPECT_EQ(c.over_1e6, 0) << method_name(m);
  }
}

// Penetrating capsule-box rows on their own. The value is minus the least separating translation, whose
// derivative is the exit direction times the witness point's velocity (the envelope of the support
// functions), so `analytic` follows it like any distance. (The deepest point's depth used before had its
// minimum where two face distances cross, and `analytic`, differentiating one face, was off by up to ~50
// times the row scale there; these rows were excluded then.)
TEST_P(CentralReferenceTest, AnalyticPenetrationRows) {
  const TrajectoryProblem& p = *problem_;
  const int R = p.rows_per_sample(), nz = p.num_z();
  StrategyResult s = run(Method::kAnalytic, p, z_);
  int rows = 0;
  double worst = 0.0;
  for (int row = 0; row < s.fn->num_rows(); ++row) {
    int sample = 0, r = 0;
    s.fn->locate(row, sample, r);
    if (!box_penetration(p, ref_.at, sample, r)) continue;
    ++rows;
    for (int c = 0; c < nz; ++c)
      if (ref_.kink[ref_.index(sample * R + r, c)] == test::kSmooth)
        worst = std::max(worst, test::relative_error(ref_, sample * R + r, c,
                                                     s.jac[static_cast<std::size_t>(row) * nz + c]));
  }
  RecordProperty("analytic_penetration_rows", rows);
  RecordProperty("analytic_penetration_worst_relative_error", sci(worst));
  EXPECT_LE(worst, 1e-6);
  // Penetrating rows are a minority of the per-span obstacle rows (measured at most 15 of 11 x 7), so the
  // exclusion above leaves the collision rows tested.
  EXPECT_LE(rows, p.num_spans() * p.layout().n_external / 3);
}

// AnalyticPenetrationRows compares only the rows that penetrate at its point, and some points have none (paper
// tasks 27 and 60, near-line fast task 27), where it passes without comparing anything. Over all the points
// there must be enough of them, at enough points, for that test to certify the penetration rows (measured: 161
// rows at 18 of the 21 points); no reference Jacobian is needed to count them.
TEST(CentralReferencePoints, HoldEnoughPenetratingRowsForThePenetrationTest) {
  int rows = 0, points = 0;
  for (const test::GradientPoint& point : test::gradient_points()) {
    const TrajectoryProblem p =
        test::gradient_problem(point.task, point.moving_boundary, point.tool, point.box_tool, point.jerk);
    const std::vector<double> z = point.z(p);
    Evaluation at;
    evaluate(p, p.solver_limits(), z.data(), at);
    // The rows AnalyticPenetrationRows walks: the analytic function's, each standing for one sample's row.
    const StrategyResult s = run(Method::kAnalytic, p, z);
    int here = 0;
    for (int row = 0; row < s.fn->num_rows(); ++row) {
      int sample = 0, r = 0;
      s.fn->locate(row, sample, r);
      here += box_penetration(p, at, sample, r);
    }
    rows += here;
    points += here > 0;
  }
  RecordProperty("penetrating_rows", rows);
  RecordProperty("points_with_penetrating_rows", points);
  EXPECT_GE(rows, 100);
  EXPECT_GE(points, 15);
}

INSTANTIATE_TEST_SUITE_P(KitchenPoints, CentralReferenceTest, ::testing::ValuesIn(test::gradient_points()),
                         [](const ::testing::TestParamInfo<test::GradientPoint>& info) {
                           return info.param.name();
                         });

}  // namespace
}  // namespace knotspan

namespace knotspan {
namespace {

// The one-sided-difference residual sees a slope jump anywhere within +-h (including at z itself, where the
// central differences agree with each other), and stays at rounding level for a smooth function.
TEST(CentralReferenceKinks, ResidualSeesAKinkAnywhereWithinTheStep) {
  const double h = test::central_step(0.3);
  auto residual = [&](auto g) {
    return test::smoothness_residual(g(0.3 - h), g(0.3 - 0.5 * h), g(0.3), g(0.3 + 0.5 * h), g(0.3 + h), h);
  };
  for (double frac : {-0.9, -0.6, -0.3, 0.0, 0.2, 0.5, 0.8}) {
    const double at = 0.3 + frac * h;
    // Slope jump 2, as |.| of a row argument.
    EXPECT_GT(residual([&](double x) { return std::abs(x - at); }), 0.1) << frac;
  }
  EXPECT_LT(residual([](double x) { return std::sin(3.0 * x) + x * x; }), 1e-9);
}

// A velocity that is exactly zero at a sample: the entries of its row with respect to the control points
// that move it are flagged as a sign switch and excluded, the rest of the row is not.
TEST(CentralReferenceKinks, ZeroVelocityAtASampleIsDetected) {
  const TrajectoryProblem p = test::gradient_problem(0, false);
  std::vector<double> z = test::GradientPoint{0, false, test::PointKind::kNearLine, 7}.z(p);
  const int sample = 50, joint = 1, deg = p.basis().degree();
  const SampleBasis& b = p.samples()[sample];
  Evaluation e;
  evaluate(p, p.solver_limits(), z.data(), e);
  int k_best = 0;
  for (int k = 0; k <= deg; ++k)
    if (p.is_mutable(b.first + k) && std::abs(b.b1[k]) > std::abs(b.b1[k_best])) k_best = k;
  ASSERT_TRUE(p.is_mutable(b.first + k_best));
  const int col = p.z_index(joint, b.first + k_best);
  z[col] -= e.states[sample].qd[joint] * e.T / b.b1[k_best];  // qd = sum_k c_k B_k'(u) / T -> 0
  const test::ReferenceJacobian ref = test::central_reference(p, p.solver_limits(), z);
  ASSERT_LT(std::abs(ref.at.states[sample].qd[joint]), 1e-12);
  const int row = sample * p.rows_per_sample() + p.layout().qd(joint);
  EXPECT_TRUE(ref.kink[ref.index(row, col)] & test::kSignSwitch);
  int flagged = 0;
  for (int k = 0; k <= deg; ++k)
    if (p.is_mutable(b.first + k))
      flagged += (ref.kink[ref.index(row, p.z_index(joint, b.first + k))] & test::kSignSwitch) != 0;
  EXPECT_GE(flagged, 1);
  // Another joint's velocity row at the same sample is untouched.
  const int other = sample * p.rows_per_sample() + p.layout().qd(joint + 1);
  for (int c = 0; c < p.num_z(); ++c) EXPECT_EQ(ref.kink[ref.index(other, c)] & test::kSignSwitch, 0) << c;
}

}  // namespace
}  // namespace knotspan
