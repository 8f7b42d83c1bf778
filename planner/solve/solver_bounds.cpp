#include "planner/solve/solver_bounds.hpp"

#include <cmath>

namespace knotspan {

SolverBounds solver_bounds(const TrajectoryProblem& problem, const SolverOptions& o, bool bound_controls) {
  const int nz = problem.num_z();
  SolverBounds b{std::vector<double>(nz, -HUGE_VAL), std::vector<double>(nz, HUGE_VAL)};
  if (bound_controls)
    for (int j = 0; j < problem.dof(); ++j)
      for (int k : problem.mutable_controls()) {
        b.lower[problem.z_index(j, k)] = problem.solver_limits().q_lower[j];
        b.upper[problem.z_index(j, k)] = problem.solver_limits().q_upper[j];
      }
  b.lower[problem.t_index()] = o.min_duration_s;
  b.upper[problem.t_index()] = o.max_duration_s;
  return b;
}

}  // namespace knotspan
