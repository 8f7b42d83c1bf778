// `spdup2`: closed-form Jacobians for q, qd, qdd; the hybrid chain rule for torque, TCP speed and collisions:
// 3 N_j finite differences per sample (not N_z), mapped to the control points through the basis tables.
#include <algorithm>

#include "planner/gradients/hybrid_sensitivity.hpp"
#include "planner/gradients/pointwise.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

namespace {

class Spdup2 final : public PointwiseConstraints {
 public:
  Spdup2(const TrajectoryProblem& p, const LimitSet& l) : PointwiseConstraints(p, l) {}

  void write_jacobian(const double*, double* jac) override {
    const int m = num_rows(), nz = problem_.num_z(), R = problem_.rows_per_sample();
    std::fill(jac, jac + static_cast<std::ptrdiff_t>(m) * nz, 0.0);
    const Families all{true, true, true, true, true};
    for (int i = 0; i < problem_.num_samples(); ++i) {
      const SampleBasis& b = problem_.samples()[i];
      hybrid_sensitivity(problem_, limits_, eval_.states[i], eval_.values[i], all, sens_);
      state_time_derivative(problem_, b, eval_.states[i], eval_.dC_dT, eval_.T, sens_);
      for (int r = 0; r < R; ++r)
        chain_row_to_z(problem_, b, eval_.T, sens_, r, jac + (static_cast<std::ptrdiff_t>(i) * R + r) * nz);
    }
  }

 private:
  RowSensitivity sens_;
};

}  // namespace

std::unique_ptr<ConstraintFunction> make_spdup2(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<Spdup2>(p, l);
}

}  // namespace knotspan
