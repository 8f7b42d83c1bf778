// `spdup3`: spdup2 plus per-knot-span aggregation (and `analytic`: the same aggregation with exact rows).
// Every row is evaluated at every sample, but the solver sees, for each knot span and row, only the worst
// sample (N_con = spans * rows_per_sample), and gradients are computed only at those samples and only for the
// families that selected them.
#include <algorithm>

#include "planner/gradients/analytic_sensitivity.hpp"
#include "planner/gradients/hybrid_sensitivity.hpp"
#include "planner/gradients/stopwatch.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

namespace {

class PerSpan final : public ConstraintFunction {
 public:
  PerSpan(const TrajectoryProblem& p, const LimitSet& l, SensitivityFn sensitivity)
      : ConstraintFunction(p, l),
        worst_(static_cast<std::size_t>(p.num_spans()) * p.rows_per_sample()),
        sensitivity_(sensitivity) {}

  int num_rows() const override { return problem_.num_spans() * problem_.rows_per_sample(); }
  void locate(int row, int& sample, int& row_in_sample) const override {
    sample = worst_[row];
    row_in_sample = row % problem_.rows_per_sample();
  }

  void evaluate(const double* z, double* values, double* jac) override {
    ++timers.evaluations;
    const int R = problem_.rows_per_sample(), spans = problem_.num_spans();
    {
      ScopedTimer t(timers.constraint_s);
      knotspan::evaluate(problem_, limits_, z, eval_);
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
    if (!jac) return;
    ScopedTimer t(timers.gradient_s);
    const int nz = problem_.num_z();
    std::fill(jac, jac + static_cast<std::ptrdiff_t>(num_rows()) * nz, 0.0);
    const RowLayout& L = problem_.layout();
    // Which coupled families each selected sample must differentiate.
    needed_.assign(problem_.num_samples(), Families{});
    selected_.assign(problem_.num_samples(), 0);
    for (int s = 0; s < spans; ++s)
      for (int r = 0; r < R; ++r) {
        const int i = worst_[s * R + r];
        selected_[i] = 1;
        Families& f = needed_[i];
        const RowFamily fam = row_family(L, r);
        f.torque |= fam == RowFamily::kTorque;
        f.tcp |= fam == RowFamily::kTcpSpeed;
        f.self |= fam == RowFamily::kSelfCollision;
        f.external |= fam == RowFamily::kCollision;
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

 private:
  std::vector<int> worst_;
  std::vector<Families> needed_;
  std::vector<char> selected_;
  RowSensitivity sens_;
  SensitivityFn sensitivity_;
};

}  // namespace

std::unique_ptr<ConstraintFunction> make_spdup3(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<PerSpan>(p, l, hybrid_sensitivity);
}

std::unique_ptr<ConstraintFunction> make_analytic(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<PerSpan>(p, l, analytic_sensitivity);
}

}  // namespace knotspan
