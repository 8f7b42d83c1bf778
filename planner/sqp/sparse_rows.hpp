#pragma once
// A constraint matrix stored by rows, exact zeros left out. knotspan's rows touch only the control points of
// one knot span per joint plus T (~15 of 61 columns at K = 16, a fixed count at any K), so a row product
// costs a quarter of a dense one at K = 16 and a tenth at K = 32, and the rows do not stream a whole dense
// matrix (0.9 MB at K = 32) through the cache once per active-set change. The Nlp hands its Jacobian rows
// over in this form (built row by row, in ascending columns), so neither it nor the QP ever fills or scans
// a dense rows x variables matrix; a dense matrix converts for tests and small problems.
#include <Eigen/Core>
#include <vector>

namespace knotspan::sqp {

class SparseRows {
 public:
  SparseRows() = default;
  explicit SparseRows(const Eigen::MatrixXd& A);

  // Row-by-row assembly: reset, then per row push its entries in ascending columns and end it. Zeros are
  // dropped, so an all-zero row (a placeholder) has no entries.
  void reset(int cols, int expected_rows = 0, int expected_entries = 0);
  void push(int col, double value) {
    if (value == 0.0) return;
    col_.push_back(col);
    val_.push_back(value);
  }
  void end_row();
  // One row given densely (`stride` apart: 1 for a row-major row, the row count for a column-major matrix).
  void append_dense_row(const double* row, int stride);
  // This matrix with `columns` more columns (elastic mode's slacks): row i gets coefficient[i] in column
  // cols() + column_of[i], or nothing where column_of[i] < 0 (rows without entries stay empty).
  SparseRows with_columns(int columns, const std::vector<int>& column_of, const Eigen::VectorXd& coefficient) const;

  int rows() const { return static_cast<int>(start_.size()) - 1; }
  int cols() const { return cols_; }
  int nonzeros(int i) const { return start_[i + 1] - start_[i]; }
  double norm(int i) const { return norm_[i]; }
  bool all_finite() const;
  // a_iᵀv
  double dot(int i, const Eigen::VectorXd& v) const {
    double s = 0.0;
    for (int k = start_[i]; k < start_[i + 1]; ++k) s += val_[k] * v[col_[k]];
    return s;
  }
  // out = Mᵀ a_i (the row's image under Mᵀ, reading only the rows of M where a_i is non-zero)
  void transpose_times_row(const Eigen::MatrixXd& M, int i, Eigen::VectorXd& out) const;
  // out += alpha (a_i − b_k), b_k row k of `other` (same columns): the change of one row between two
  // linearisations, element by element as the dense difference.
  void add_row_difference(int i, const SparseRows& other, int k, double alpha, Eigen::VectorXd& out) const;
  Eigen::VectorXd times(const Eigen::VectorXd& v) const;            // A v
  Eigen::VectorXd transpose_times(const Eigen::VectorXd& w) const;  // Aᵀ w
  Eigen::MatrixXd to_dense() const;

 private:
  int cols_ = 0;
  std::vector<int> start_{0}, col_;
  std::vector<double> val_;
  std::vector<double> norm_;
};

}  // namespace knotspan::sqp
