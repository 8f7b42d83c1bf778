// The robust torque rows (--robust: the worst torque over a box of plants, robust_torque.hpp) in every gradient
// strategy against the Richardson central-difference reference of the rows themselves (central_difference.hpp),
// with the thresholds of test_central_reference.cpp; and the torque-rate rows of a robot with torque-rate
// limits. Entries where the bound's vertex switches within the step are kinks the reference flags as
// unresolved.
#include <gtest/gtest.h>

#include "gradients/central_difference.hpp"
#include "gradients/gradient_points.hpp"
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {
namespace {

ProblemOptions robust_options() {
  ProblemOptions o;
  o.robust.has_payload = true;
  o.robust.payload_max_kg = 5.0;
  o.robust.inertia_fraction = 0.1;
  o.robust.friction_Nm = 1.0;
  return o;
}

void compare_rows(const TrajectoryProblem& p, const std::vector<double>& z, RowFamily family) {
  const test::ReferenceJacobian ref = test::central_reference(p, p.solver_limits(), z);
  const int R = p.rows_per_sample(), nz = p.num_z();
  for (Method m : {Method::kBaseline, Method::kSpdup1, Method::kSpdup2, Method::kSpdup3, Method::kAnalytic}) {
    const double threshold = m == Method::kSpdup2 || m == Method::kSpdup3 ? 1e-4 : 1e-6;
    auto fn = make_constraint_function(m, p, p.solver_limits());
    std::vector<double> values(fn->num_rows()), jac(static_cast<std::size_t>(fn->num_rows()) * nz);
    fn->evaluate(z.data(), values.data(), jac.data());
    int compared = 0, excluded = 0, failed = 0;
    for (int row = 0; row < fn->num_rows(); ++row) {
      int sample = 0, r = 0;
      fn->locate(row, sample, r);
      if (row_family(p.layout(), r) != family) continue;
      EXPECT_EQ(values[row], ref.at.g(r, sample));
      const int ref_row = sample * R + r;
      for (int c = 0; c < nz; ++c) {
        const std::size_t at = ref.index(ref_row, c);
        if (ref.kink[at] != test::kSmooth) {
          ++excluded;
          continue;
        }
        ++compared;
        const double value = jac[static_cast<std::size_t>(row) * nz + c];
        const double rel = test::relative_error(ref, ref_row, c, value);
        if (rel > threshold && ++failed <= 5)
          ADD_FAILURE() << method_name(m) << " " << p.row_name(r) << " sample " << sample << " col " << c << ": "
                        << value << " vs " << ref.jac[at] << " (relative error " << rel << ")";
      }
    }
    EXPECT_GT(compared, 100) << method_name(m);
    EXPECT_LE(excluded, 0.02 * (compared + excluded)) << method_name(m);
  }
}

TEST(RobustRows, TorqueRowGradientsMatchTheReferenceInEveryStrategy) {
  const test::Kitchen& k = test::kitchen();
  const Task& t = k.tasks.tasks[9];
  const TrajectoryProblem p(k.world, t.start, t.goal, robust_options());
  const std::vector<double> z =
      test::GradientPoint{9, false, test::PointKind::kNearLineFast, 900}.z(p);
  compare_rows(p, z, RowFamily::kTorque);
}

TEST(RobustRows, TorqueRateRowGradientsMatchTheReferenceInEveryStrategy) {
  const World& w = test::kitchen_with_jerk_limits();
  const Task& t = test::kitchen().tasks.tasks[27];
  const TrajectoryProblem p(w, t.start, t.goal, robust_options());
  const std::vector<double> z =
      test::GradientPoint{27, false, test::PointKind::kNearLineFast, 901}.z(p);
  compare_rows(p, z, RowFamily::kTorqueRate);
}

TEST(RobustRows, RobustRowsLieAboveTheNominalRows) {
  const test::Kitchen& k = test::kitchen();
  const Task& t = k.tasks.tasks[9];
  const TrajectoryProblem nominal(k.world, t.start, t.goal, ProblemOptions{}),
      robust(k.world, t.start, t.goal, robust_options());
  const std::vector<double> z =
      test::GradientPoint{9, false, test::PointKind::kNearLineFast, 902}.z(nominal);
  Evaluation a, b;
  a.resize(nominal);
  b.resize(robust);
  evaluate(nominal, nominal.true_limits(), z.data(), a);
  evaluate(robust, robust.true_limits(), z.data(), b);
  const RowLayout& L = nominal.layout();
  for (int i = 0; i < nominal.num_samples(); ++i)
    for (int j = 0; j < L.dof; ++j) {
      // The row of a heavier, reserved plant: its torque is at least the nominal one, against a lower limit.
      EXPECT_GE(std::abs(b.values[i].tau[j]), std::abs(a.values[i].tau[j]) - 1e-9);
      EXPECT_GT(b.g(L.tau(j), i), a.g(L.tau(j), i));
      // Every other row is the nominal one.
      EXPECT_EQ(b.g(L.tcp(), i), a.g(L.tcp(), i));
    }
}

}  // namespace
}  // namespace knotspan
