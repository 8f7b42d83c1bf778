#include "planner/gradients/per_span.hpp"

#include <algorithm>

namespace knotspan {

PerSpan::PerSpan(const TrajectoryProblem& p, const LimitSet& l, SensitivityFn sensitivity)
    : ConstraintFunction(p, l),
      worst_(static_cast<std::size_t>(p.num_spans()) * p.rows_per_sample()),
      sensitivity_(sensitivity) {}

void PerSpan::write_values(double* values) {
  const int R = problem_.rows_per_sample();
  // Worst sample per (span, row); the first one on ties, so results are deterministic.
  std::fill(values, values + num_rows(), -1e300);
  for (int i = 0; i < problem_.num_samples(); ++i) {
    const int s = problem_.samples()[i].span;
    for (int r = 0; r < R; ++r) {
      const double g = eval_.g(r, i);
      double& slot = values[s * R + r];
      if (g > slot) {
        slot = g;
        worst_[s * R + r] = i;
      }
    }
  }
}

void PerSpan::write_jacobian(const double*, double* jac) {
  const int R = problem_.rows_per_sample(), spans = problem_.num_spans(), nz = problem_.num_z();
  std::fill(jac, jac + static_cast<std::ptrdiff_t>(num_rows()) * nz, 0.0);
  const RowLayout& L = problem_.layout();
  // Which coupled families each selected sample must differentiate.
  needed_.assign(problem_.num_samples(), Families{});
  selected_.assign(problem_.num_samples(), 0);
  for (int s = 0; s < spans; ++s)
    for (int r = 0; r < R; ++r) {
      const int i = worst_[s * R + r];
      selected_[i] = 1;
      needed_[i].add(row_family(L, r));
    }
  for (int i = 0; i < problem_.num_samples(); ++i) {
    if (!selected_[i]) continue;
    const SampleBasis& b = problem_.samples()[i];
    sensitivity_(problem_, limits_, eval_.states[i], eval_.values[i], needed_[i], sens_);
    state_time_derivative(problem_, b, eval_.states[i], eval_.dC_dT, eval_.T, sens_);
    const int s = b.span;
    for (int r = 0; r < R; ++r)
      if (worst_[s * R + r] == i)
        chain_row_to_z(problem_, b, eval_.T, sens_, r, jac + (static_cast<std::ptrdiff_t>(s) * R + r) * nz);
  }
}

}  // namespace knotspan
