#include "planner/solve/time_optimality.hpp"

#include <array>
#include <limits>

#include "planner/problem/sample_evaluation.hpp"

namespace knotspan {

TimingMargin timing_margin(const TrajectoryProblem& problem, const double* z) {
  // Sample by sample, with the motion values only: the duration-dependent rows read no distance, and a
  // whole Evaluation (~3.5 kB a sample) would cost more to allocate than to fill at many samples.
  const SampleContext& ctx = problem.context();
  const RowLayout& L = problem.layout();
  const double T = z[problem.t_index()];
  Eigen::MatrixXd C;
  problem.control_points(z, C);
  SampleState s;
  SampleValues v;
  std::array<double, kMaxRowsPerSample> g{};
  TimingMargin m;
  m.value = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < problem.num_samples(); ++i) {
    problem.sample_state(C, T, problem.samples()[i], s);
    evaluate_motion(ctx, s, v);
    constraint_rows(ctx, problem.solver_limits(), s, v, g.data());
    for (int r = 0; r < L.rows(); ++r) {
      if (!depends_on_duration(row_family(L, r))) continue;
      if (g[r] > m.value) {
        m.value = g[r];
        m.row = problem.row_name(r);
        m.time_s = problem.samples()[i].u * T;
      }
    }
  }
  return m;
}

bool is_binding(const TimingMargin& m, double tolerance) {
  return m.value >= -tolerance;
}

}  // namespace knotspan
