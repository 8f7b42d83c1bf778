#include "planner/solve/sqp_callback.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlopt.hpp>

namespace knotspan {

namespace {

constexpr double kProgress = 1e-4;
constexpr int kStallIterations = 3;
constexpr double kHover = 3e-3;

}  // namespace

bool SqpCallback::out_of_time() {
  if (deadline_.passed() || fn_.stopped()) timed_out_ = true;
  return timed_out_;
}

SqpCallback::SqpCallback(ConstraintFunction& fn, const TrajectoryProblem& problem, bool skip_position_rows,
                         const std::atomic<bool>* cancel, bool stop_on_convergence, const Deadline& deadline)
    : fn_(fn),
      problem_(problem),
      cancel_(cancel),
      deadline_(deadline),
      m_full_(fn.num_rows()),
      t_index_(problem.t_index()),
      values_(m_full_),
      jacobian_(static_cast<std::size_t>(m_full_) * problem.num_z()),
      row_in_sample_(m_full_),
      stop_on_convergence_(stop_on_convergence) {
  for (int i = 0; i < m_full_; ++i) {
    int sample = 0;
    fn_.locate(i, sample, row_in_sample_[i]);
    if (!(skip_position_rows && row_family(problem.layout(), row_in_sample_[i]) == RowFamily::kPosition))
      rows_.push_back(i);
  }
  if (rows_.empty()) rows_.push_back(0);  // NLopt's mconstraint needs a row
}

void SqpCallback::evaluate_at(const double* z) {
  fn_.evaluate(z, values_.data(), nullptr);
  last_worst_ = *std::max_element(values_.begin(), values_.end());
}

bool SqpCallback::acceptable_at(const double* z) {
  evaluate_at(z);
  return acceptable(values_.data());
}

bool SqpCallback::acceptable(const double* values) const {
  const RowLayout& L = problem_.layout();
  for (int i = 0; i < m_full_; ++i)
    if (values[i] > (L.is_collision(row_in_sample_[i]) ? kAcceptClearance_m : kAcceptNormalised))
      return false;
  return true;
}

double SqpCallback::objective(unsigned n, const double* x, double* grad, void* data) {
  const int t = static_cast<SqpCallback*>(data)->t_index_;
  if (grad) {
    std::fill(grad, grad + n, 0.0);
    grad[t] = 1.0;
  }
  return x[t];
}

void SqpCallback::constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                              void* data) {
  auto* cb = static_cast<SqpCallback*>(data);
  if (cb->cancelled()) throw nlopt::forced_stop();
  if (cb->out_of_time()) throw nlopt::forced_stop();
  cb->fn_.evaluate(x, cb->values_.data(), grad ? cb->jacobian_.data() : nullptr);
  if (cb->fn_.stopped() && cb->out_of_time()) throw nlopt::forced_stop();  // its Jacobian is not whole
  double worst = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < cb->m_full_; ++i) {
    const double v = cb->values_[i];
    if (!std::isfinite(v)) {
      int sample = 0, row = 0;
      cb->fn_.locate(i, sample, row);
      cb->nonfinite_ = "non-finite constraint value (row " + std::to_string(row) + " at sample " +
                       std::to_string(sample) + ")";
      throw nlopt::forced_stop();
    }
    worst = std::max(worst, v);
  }
  cb->last_worst_ = worst;
  for (unsigned k = 0; k < m; ++k) result[k] = cb->values_[cb->rows_[k]];
  if (grad) {
    for (unsigned k = 0; k < m; ++k) {
      const double* row = cb->jacobian_.data() + static_cast<std::ptrdiff_t>(cb->rows_[k]) * n;
      for (unsigned c = 0; c < n; ++c)
        if (!std::isfinite(row[c])) {
          cb->nonfinite_ = "non-finite constraint gradient";
          throw nlopt::forced_stop();
        }
      std::memcpy(grad + static_cast<std::ptrdiff_t>(k) * n, row, sizeof(double) * n);
    }
  }
  cb->track(x, n, grad != nullptr);
}

void SqpCallback::track(const double* x, unsigned n, bool with_gradient) {
  // SLSQP's last iterate is not always its best: remember the shortest feasible and acceptable points.
  const double T = x[t_index_];
  if (last_worst_ <= 0.0 && T < best_feasible_T_) {
    best_feasible_T_ = T;
    best_feasible_.assign(x, x + n);
  }
  if (T < best_acceptable_T_ && acceptable(values_.data())) {
    best_acceptable_T_ = T;
    best_acceptable_.assign(x, x + n);
    if (T < progress_T_ * (1.0 - kProgress)) {
      progress_T_ = T;
      stalled_ = 0;
    }
  }
  if (with_gradient) last_iterate_.assign(x, x + n);
  if (!with_gradient || best_acceptable_.empty() || !stop_on_convergence_) return;
  if (std::abs(T - best_acceptable_T_) > kHover * best_acceptable_T_) stalled_ = 0;
  if (++stalled_ > kStallIterations) {
    converged_ = true;
    throw nlopt::forced_stop();
  }
}

}  // namespace knotspan
