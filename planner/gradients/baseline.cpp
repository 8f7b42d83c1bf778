// `baseline`: every row at every sample; the Jacobian by central differences on every entry of z
// (2 N_z + 1 full evaluations per gradient).
#include <algorithm>

#include "planner/gradients/pointwise.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

namespace {

class Baseline final : public PointwiseConstraints {
 public:
  Baseline(const TrajectoryProblem& p, const LimitSet& l) : PointwiseConstraints(p, l), z_(p.num_z()) {}

  void write_jacobian(const double* z, double* jac) override {
    const int m = num_rows(), nz = problem_.num_z();
    std::copy(z, z + nz, z_.begin());
    for (int c = 0; c < nz; ++c) {
      if (stop_now()) return;  // two full evaluations a column: the time limit is seen between them
      const double h = central_step(z[c]);
      z_[c] = z[c] + h;
      if (!evaluate_into(z_.data(), scratch_)) return;
      for (int r = 0; r < m; ++r) jac[static_cast<std::ptrdiff_t>(r) * nz + c] = scratch_.g.data()[r];
      z_[c] = z[c] - h;
      if (!evaluate_into(z_.data(), scratch_)) return;
      z_[c] = z[c];
      for (int r = 0; r < m; ++r) {
        double& d = jac[static_cast<std::ptrdiff_t>(r) * nz + c];
        d = (d - scratch_.g.data()[r]) / (2.0 * h);
      }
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
