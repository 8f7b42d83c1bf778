#include "planner/solve/sqp_nlp.hpp"

#include <cmath>

#include "planner/solve/solver_bounds.hpp"
#include "planner/solve/sqp_callback.hpp"

namespace knotspan {

KnotspanNlp::KnotspanNlp(ConstraintFunction& fn, const TrajectoryProblem& problem, const SolverOptions& o)
    : fn_(fn), options_(o), t0_(std::chrono::steady_clock::now()) {
  const int nz = problem.num_z(), m = fn.num_rows();
  const bool skip = o.skip_position_rows && o.bound_control_points;
  std::vector<double> tol;
  for (int i = 0; i < m; ++i) {
    int sample = 0, row = 0;
    fn.locate(i, sample, row);
    if (skip && row_family(problem.layout(), row) == RowFamily::kPosition) continue;
    rows_.push_back(i);
    tol.push_back(problem.layout().is_collision(row) ? kAcceptClearance_m : kAcceptNormalised);
  }
  tolerances_ = Eigen::Map<const Eigen::VectorXd>(tol.data(), static_cast<Eigen::Index>(tol.size()));
  cost_ = Eigen::VectorXd::Unit(nz, problem.t_index());
  // Same bounds as the SLSQP path.
  const SolverBounds b = solver_bounds(problem, o, o.bound_control_points);
  lower_ = Eigen::Map<const Eigen::VectorXd>(b.lower.data(), nz);
  upper_ = Eigen::Map<const Eigen::VectorXd>(b.upper.data(), nz);
  values_.resize(m);
  jacobian_.resize(static_cast<std::size_t>(m) * nz);
}

bool KnotspanNlp::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd* J) {
  const int nz = num_variables(), m = num_rows();
  fn_.evaluate(z.data(), values_.data(), J ? jacobian_.data() : nullptr);
  g.resize(m);
  for (int k = 0; k < m; ++k) g[k] = values_[rows_[k]];
  if (J) {
    J->resize(m, nz);
    for (int k = 0; k < m; ++k)
      J->row(k) = Eigen::Map<const Eigen::RowVectorXd>(
          jacobian_.data() + static_cast<std::ptrdiff_t>(rows_[k]) * nz, nz);
  }
  return true;  // the SQP checks finiteness itself
}

bool KnotspanNlp::should_stop() {
  if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) return true;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count() >=
         options_.time_limit_s;
}

}  // namespace knotspan
