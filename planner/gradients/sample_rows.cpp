#include "planner/gradients/sample_rows.hpp"

#include <algorithm>

#include "planner/gradients/analytic_sensitivity.hpp"
#include "planner/gradients/stopwatch.hpp"

namespace knotspan {

SampleRows::SampleRows(Method method, const TrajectoryProblem& problem, const LimitSet& limits)
    : problem_(problem), limits_(limits), z_(problem.num_z()) {
  switch (method) {
    case Method::kSpdup3:
      sensitivity_ = hybrid_sensitivity;
      break;
    case Method::kAnalytic:
      sensitivity_ = analytic_sensitivity;
      break;
    case Method::kSpdup2:
      sensitivity_ = hybrid_sensitivity;
      every_sample_ = true;
      break;
    case Method::kBaseline:
    case Method::kSpdup1:
      // Their Jacobians are finite differences on z: every row comes at the same price.
      full_ = make_constraint_function(method, problem, limits);
      full_jac_.resize(static_cast<std::size_t>(full_->num_rows()) * problem.num_z());
      break;
  }
}  // eval_ is sized at the first values() (which the deadline may stop part-way)

void SampleRows::values(const double* z, double* g) {
  std::copy(z, z + problem_.num_z(), z_.begin());
  if (full_) {
    full_->evaluate(z, g, nullptr);
    return;
  }
  ++timers_.evaluations;
  ScopedTimer t(timers_.constraint_s);
  // Cut short at the deadline: g is not z's, and the caller, seeing the deadline passed, does not use it.
  knotspan::evaluate(problem_, limits_, z, eval_, far_.empty() ? nullptr : far_.data(), &deadline_);
  std::copy(eval_.g.data(), eval_.g.data() + eval_.g.size(), g);
}

void SampleRows::jacobian(const std::vector<int>& rows, sqp::SparseRows& J) {
  const int nz = problem_.num_z(), R = problem_.rows_per_sample();
  if (full_) {
    full_->jacobian_after_values(z_.data(), full_jac_.data());
    J.reset(nz, static_cast<int>(rows.size()));
    for (int row : rows) J.append_dense_row(full_jac_.data() + static_cast<std::ptrdiff_t>(row) * nz, 1);
    return;
  }
  ScopedTimer t(timers_.gradient_s);
  // A row touches one span's p + 1 control points per joint and T.
  J.reset(nz, static_cast<int>(rows.size()),
          static_cast<int>(rows.size()) * (problem_.dof() * (problem_.basis().degree() + 1) + 1));
  const RowLayout& L = problem_.layout();
  needed_.assign(problem_.num_samples(), Families{});
  std::vector<char> wanted(problem_.num_samples(), every_sample_ ? 1 : 0);
  for (int row : rows) {
    wanted[row / R] = 1;
    needed_[row / R].add(row_family(L, row % R));
  }
  const Families all{true, true, true, true, true};
  std::size_t k = 0;  // rows are ascending, so a sample's rows are consecutive
  for (int i = 0; i < problem_.num_samples(); ++i) {
    if (!wanted[i]) continue;
    if (i % 8 == 7 && deadline_.passed()) {  // the rest left empty: every row is there, none is used
      for (; k < rows.size(); ++k) J.end_row();
      return;
    }
    const SampleBasis& b = problem_.samples()[i];
    sensitivity_(problem_, limits_, eval_.states[i], eval_.values[i], every_sample_ ? all : needed_[i], sens_);
    state_time_derivative(problem_, b, eval_.states[i], eval_.dC_dT, eval_.T, sens_);
    for (; k < rows.size() && rows[k] / R == i; ++k) chain_row_to_z(problem_, b, eval_.T, sens_, rows[k] % R, J);
  }
}

}  // namespace knotspan
