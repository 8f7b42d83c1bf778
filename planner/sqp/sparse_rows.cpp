#include "planner/sqp/sparse_rows.hpp"

#include <cmath>

namespace knotspan::sqp {

SparseRows::SparseRows(const Eigen::MatrixXd& A) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  reset(n, m);
  for (int i = 0; i < m; ++i) append_dense_row(A.data() + i, m);
}

void SparseRows::reset(int cols, int expected_rows, int expected_entries) {
  cols_ = cols;
  start_.assign(1, 0);
  col_.clear();
  val_.clear();
  norm_.clear();
  start_.reserve(expected_rows + 1);
  norm_.reserve(expected_rows);
  col_.reserve(expected_entries);
  val_.reserve(expected_entries);
}

void SparseRows::end_row() {
  const int begin = start_.back(), end = static_cast<int>(col_.size());
  double s = 0.0;  // summed in ascending columns, as the dense constructor does
  for (int k = begin; k < end; ++k) s += val_[k] * val_[k];
  norm_.push_back(std::sqrt(s));
  start_.push_back(end);
}

void SparseRows::append_dense_row(const double* row, int stride) {
  for (int j = 0; j < cols_; ++j) push(j, row[static_cast<std::ptrdiff_t>(j) * stride]);
  end_row();
}

SparseRows SparseRows::with_columns(int columns, const std::vector<int>& column_of,
                                    const Eigen::VectorXd& coefficient) const {
  SparseRows out;
  out.reset(cols_ + columns, rows(), static_cast<int>(col_.size()) + rows());
  for (int i = 0; i < rows(); ++i) {
    for (int k = start_[i]; k < start_[i + 1]; ++k) out.push(col_[k], val_[k]);
    if (nonzeros(i) > 0 && column_of[static_cast<std::size_t>(i)] >= 0)
      out.push(cols_ + column_of[static_cast<std::size_t>(i)], coefficient[i]);
    out.end_row();
  }
  return out;
}

bool SparseRows::all_finite() const {
  for (double v : val_)
    if (!std::isfinite(v)) return false;
  return true;
}

void SparseRows::transpose_times_row(const Eigen::MatrixXd& M, int i, Eigen::VectorXd& out) const {
  out.setZero(M.cols());
  for (int k = start_[i]; k < start_[i + 1]; ++k) out.noalias() += val_[k] * M.row(col_[k]).transpose();
}

void SparseRows::add_row_difference(int i, const SparseRows& other, int k, double alpha,
                                    Eigen::VectorXd& out) const {
  int a = start_[i], b = other.start_[k];
  const int a_end = start_[i + 1], b_end = other.start_[k + 1];
  while (a < a_end || b < b_end) {
    const int ca = a < a_end ? col_[a] : cols_, cb = b < b_end ? other.col_[b] : cols_;
    // A column missing from one row is its zero there: the same value the dense difference gives.
    if (ca == cb)
      out[ca] += alpha * (val_[a++] - other.val_[b++]);
    else if (ca < cb)
      out[ca] += alpha * val_[a++];
    else
      out[cb] += alpha * -other.val_[b++];
  }
}

Eigen::VectorXd SparseRows::times(const Eigen::VectorXd& v) const {
  Eigen::VectorXd out(rows());
  for (int i = 0; i < rows(); ++i) out[i] = dot(i, v);
  return out;
}

Eigen::VectorXd SparseRows::transpose_times(const Eigen::VectorXd& w) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(cols_);
  for (int i = 0; i < rows(); ++i)
    for (int k = start_[i]; k < start_[i + 1]; ++k) out[col_[k]] += w[i] * val_[k];
  return out;
}

Eigen::MatrixXd SparseRows::to_dense() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows(), cols_);
  for (int i = 0; i < rows(); ++i)
    for (int k = start_[i]; k < start_[i + 1]; ++k) A(i, col_[k]) = val_[k];
  return A;
}

}  // namespace knotspan::sqp
