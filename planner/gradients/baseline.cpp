// `baseline`: every row at every sample; the Jacobian by forward differences on every entry of z
// (N_z + 1 full evaluations per gradient).
#include <algorithm>

#include "planner/gradients/pointwise.hpp"
#include "planner/gradients/stopwatch.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

namespace {

class Baseline final : public PointwiseConstraints {
 public:
  Baseline(const TrajectoryProblem& p, const LimitSet& l) : PointwiseConstraints(p, l), z_(p.num_z()) {
    scratch_.resize(p);
  }

  void evaluate(const double* z, double* values, double* jac) override {
    ++timers.evaluations;
    evaluate_values_only(z, values);
    if (!jac) return;
    ScopedTimer t(timers.gradient_s);
    const int m = num_rows(), nz = problem_.num_z();
    std::copy(z, z + nz, z_.begin());
    for (int c = 0; c < nz; ++c) {
      const double h = kFiniteDifferenceStep;
      z_[c] = z[c] + h;
      knotspan::evaluate(problem_, limits_, z_.data(), scratch_);
      z_[c] = z[c];
      const double* g1 = scratch_.g.data();
      const double* g0 = eval_.g.data();
      for (int r = 0; r < m; ++r) jac[static_cast<std::ptrdiff_t>(r) * nz + c] = (g1[r] - g0[r]) / h;
    }
  }

 private:
  std::vector<double> z_;
  Evaluation scratch_;
};

}  // namespace

std::unique_ptr<ConstraintFunction> make_baseline(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<Baseline>(p, l);
}

}  // namespace knotspan
