// `spdup1`: the baseline's central differences, computed only where B-spline local support and joint
// separability allow a non-zero (eq. 9): perturbing c_{k,j} re-evaluates only the samples whose p + 1
// non-zero basis functions include k, and only joint j's kinematic rows plus the coupled rows.
#include <algorithm>

#include "planner/gradients/pointwise.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

namespace {

class Spdup1 final : public PointwiseConstraints {
 public:
  Spdup1(const TrajectoryProblem& p, const LimitSet& l) : PointwiseConstraints(p, l), z_(p.num_z()) {
    g1_.resize(p.rows_per_sample());
  }

  void write_jacobian(const double* z, double* jac) override {
    const int m = num_rows(), nz = problem_.num_z(), R = problem_.rows_per_sample(), n = problem_.dof();
    const int p = problem_.basis().degree();
    const RowLayout& L = problem_.layout();
    std::fill(jac, jac + static_cast<std::ptrdiff_t>(m) * nz, 0.0);
    auto at = [&](int sample, int row, int col) -> double& {
      return jac[(static_cast<std::ptrdiff_t>(sample) * R + row) * nz + col];
    };

    // T moves every sample: a full re-evaluation, as in the baseline.
    const int tc = problem_.t_index();
    std::copy(z, z + nz, z_.begin());
    const double ht = central_step(z[tc]);
    z_[tc] = z[tc] + ht;
    if (!evaluate_into(z_.data(), scratch_)) return;
    for (int i = 0; i < problem_.num_samples(); ++i)
      for (int r = 0; r < R; ++r) at(i, r, tc) = scratch_.g(r, i);
    z_[tc] = z[tc] - ht;
    if (!evaluate_into(z_.data(), scratch_)) return;
    for (int i = 0; i < problem_.num_samples(); ++i)
      for (int r = 0; r < R; ++r) at(i, r, tc) = (at(i, r, tc) - scratch_.g(r, i)) / (2.0 * ht);

    Eigen::MatrixXd& C = eval_.C;
    SampleState s;
    SampleValues v;
    for (int j = 0; j < n; ++j) {
      for (int k : problem_.mutable_controls()) {
        if (stop_now()) return;  // the time limit is seen between columns
        const int col = problem_.z_index(j, k);
        const double saved = C(k, j);
        const double h = central_step(saved);  // the same step as the baseline's on this z entry
        for (const double side : {1.0, -1.0}) {
          C(k, j) = saved + side * h;
          // The samples of one control point's support are consecutive: one coherent broad-phase sequence.
          broad_.reset(L.n_external, static_cast<int>(problem_.scene().obstacles.size()));
          for (int i = 0; i < problem_.num_samples(); ++i) {
            const SampleBasis& b = problem_.samples()[i];
            if (k < b.first || k > b.first + p) continue;
            problem_.sample_state(C, eval_.T, b, s);
            evaluate_values(problem_.context(), s, v, &broad_);
            constraint_rows(problem_.context(), limits_, s, v, g1_.data());
            // First pass: g(z + h); second: (g(z + h) - g(z - h)) / 2h, in the baseline's operation order.
            auto set = [&](int r) {
              double& d = at(i, r, col);
              d = side > 0.0 ? g1_[r] : (d - g1_[r]) / (2.0 * h);
            };
            for (int r : {L.q(j), L.qd(j), L.qdd(j)}) set(r);
            if (L.has_jerk()) set(L.jerk(j));
            for (int r = L.tau(0); r < R; ++r) set(r);
          }
        }
        C(k, j) = saved;
      }
    }
  }

 private:
  std::vector<double> z_, g1_;
  Evaluation scratch_;
  CoherentBroadPhase broad_;
};

}  // namespace

std::unique_ptr<ConstraintFunction> make_spdup1(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<Spdup1>(p, l);
}

}  // namespace knotspan
