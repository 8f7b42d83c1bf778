#include "planner/sqp/sparse_rows.hpp"

#include <cmath>

namespace knotspan::sqp {

SparseRows::SparseRows(const Eigen::MatrixXd& A) {
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  // Two passes down the columns (contiguous in column-major A): count per row, then fill.
  start_.assign(m + 1, 0);
  for (int j = 0; j < n; ++j) {
    const double* a = A.col(j).data();
    for (int i = 0; i < m; ++i) start_[i + 1] += a[i] != 0.0;
  }
  for (int i = 0; i < m; ++i) start_[i + 1] += start_[i];
  col_.resize(start_[m]);
  val_.resize(start_[m]);
  std::vector<int> next(start_.begin(), start_.end() - 1);
  norm_.setZero(m);
  for (int j = 0; j < n; ++j) {
    const double* a = A.col(j).data();
    for (int i = 0; i < m; ++i)
      if (a[i] != 0.0) {
        col_[next[i]] = j;
        val_[next[i]++] = a[i];
        norm_[i] += a[i] * a[i];
      }
  }
  norm_ = norm_.cwiseSqrt();
}

void SparseRows::transpose_times_row(const Eigen::MatrixXd& M, int i, Eigen::VectorXd& out) const {
  out.setZero(M.cols());
  for (int k = start_[i]; k < start_[i + 1]; ++k) out.noalias() += val_[k] * M.row(col_[k]).transpose();
}

}  // namespace knotspan::sqp
