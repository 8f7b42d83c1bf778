#include "planner/solve/time_optimality.hpp"

#include <limits>

#include "planner/problem/evaluation.hpp"

namespace knotspan {

TimingMargin timing_margin(const TrajectoryProblem& problem, const double* z) {
  Evaluation e;
  evaluate(problem, problem.solver_limits(), z, e);
  const RowLayout& L = problem.layout();
  TimingMargin m;
  m.value = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < problem.num_samples(); ++i)
    for (int r = 0; r < L.rows(); ++r) {
      if (!depends_on_duration(row_family(L, r))) continue;
      const double g = e.g(r, i);
      if (g > m.value) {
        m.value = g;
        m.row = problem.row_name(r);
        m.time_s = problem.samples()[i].u * e.T;
      }
    }
  return m;
}

bool is_binding(const TimingMargin& m, double tolerance) {
  return m.value >= -tolerance;
}

}  // namespace knotspan
