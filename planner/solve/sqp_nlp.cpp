#include "planner/solve/sqp_nlp.hpp"

#include <cmath>
#include <limits>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/solver_bounds.hpp"
#include "planner/solve/sqp_callback.hpp"

namespace knotspan {

KnotspanNlp::KnotspanNlp(const TrajectoryProblem& problem, const SolverOptions& o)
    : problem_(problem),
      fn_(o.method, problem, problem.solver_limits()),
      options_(o),
      deadline_(stage_options(o).deadline) {
  fn_.stop_by(deadline_);
  const int nz = problem.num_z(), m = fn_.num_rows(), R = problem.rows_per_sample();
  const bool skip = o.skip_position_rows && o.bound_control_points;
  std::vector<double> tol;
  for (int i = 0; i < m; ++i) {
    const int row = i % R;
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
}

void KnotspanNlp::values(const Eigen::VectorXd& z, Eigen::VectorXd& g) {
  fn_.values(z.data(), values_.data());
  g.resize(num_rows());
  for (int k = 0; k < num_rows(); ++k) g[k] = values_[rows_[k]];
}

void KnotspanNlp::jacobian(const std::vector<int>& rows, sqp::SparseRows& J) {
  asked_.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) asked_[k] = rows_[rows[k]];
  fn_.jacobian(asked_, J);
}

void KnotspanNlp::relax_far_rows(double activity, const std::vector<int>& exact) {
  const RowLayout& L = problem_.layout();
  const int ne = L.n_external, R = problem_.rows_per_sample();
  // The unmeasured row's -1 must itself lie beyond the ε-active set; 1 µm keeps a distance within rounding
  // of the boundary exact.
  constexpr double kSlack_m = 1e-6;
  const double beyond = activity * kAcceptClearance_m + kSlack_m;
  if (!(activity > 0.0) || !(beyond < 0.5)) {
    fn_.set_far({});
    return;
  }
  far_.resize(static_cast<std::size_t>(problem_.num_samples()) * ne);
  const LimitSet& lim = problem_.solver_limits();
  for (int i = 0; i < problem_.num_samples(); ++i)
    for (int e = 0; e < ne; ++e) {
      const double far = lim.external_min_m[e] + beyond;  // the certificates need far >= 0
      far_[static_cast<std::size_t>(i) * ne + e] = far >= 0.0 ? far : std::numeric_limits<double>::infinity();
    }
  for (int k : exact) {
    const int row = rows_[k] % R;
    if (row >= L.external(0) && row < L.external(ne))
      far_[static_cast<std::size_t>(rows_[k] / R) * ne + (row - L.external(0))] =
          std::numeric_limits<double>::infinity();
  }
  fn_.set_far(far_);
}

void KnotspanNlp::locate(int row, int& sample, int& row_in_sample) const {
  sample = rows_[row] / problem_.rows_per_sample();
  row_in_sample = rows_[row] % problem_.rows_per_sample();
}

int KnotspanNlp::element_of_row(int row) const {
  return problem_.samples()[rows_[row] / problem_.rows_per_sample()].span;
}

std::vector<int> KnotspanNlp::element_variables(int span) const {
  // The mutable control points with a non-zero basis function at one of the span's samples, and T.
  std::vector<char> support(static_cast<std::size_t>(problem_.basis().num_control()), 0);
  for (const SampleBasis& b : problem_.samples())
    if (b.span == span)
      for (int r = 0; r <= problem_.basis().degree(); ++r) support[static_cast<std::size_t>(b.first + r)] = 1;
  std::vector<int> v;
  for (int j = 0; j < problem_.dof(); ++j)
    for (int k = 0; k < problem_.basis().num_control(); ++k)
      if (support[static_cast<std::size_t>(k)] && problem_.is_mutable(k)) v.push_back(problem_.z_index(j, k));
  v.push_back(problem_.t_index());
  return v;
}

bool KnotspanNlp::should_stop() {
  if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) return true;
  return deadline_.passed();
}

}  // namespace knotspan
