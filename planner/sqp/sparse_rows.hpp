#pragma once
// The QP's constraint matrix A stored by rows, exact zeros left out. knotspan's rows touch only the control
// points of one knot span per joint plus T (~15 of 61 columns at K = 16, a fixed count at any K), so a row
// product costs a quarter of a dense one at K = 16 and a tenth at K = 32, and the rows no longer stream the
// whole column-major A (0.9 MB at K = 32) through the cache once per active-set change.
#include <Eigen/Core>
#include <vector>

namespace knotspan::sqp {

class SparseRows {
 public:
  explicit SparseRows(const Eigen::MatrixXd& A);

  int rows() const { return static_cast<int>(start_.size()) - 1; }
  int nonzeros(int i) const { return start_[i + 1] - start_[i]; }
  double norm(int i) const { return norm_[i]; }
  // a_iᵀv
  double dot(int i, const Eigen::VectorXd& v) const {
    double s = 0.0;
    for (int k = start_[i]; k < start_[i + 1]; ++k) s += val_[k] * v[col_[k]];
    return s;
  }
  // out = Mᵀ a_i (the row's image under Mᵀ, reading only the rows of M where a_i is non-zero)
  void transpose_times_row(const Eigen::MatrixXd& M, int i, Eigen::VectorXd& out) const;

 private:
  std::vector<int> start_, col_;
  std::vector<double> val_;
  Eigen::VectorXd norm_;
};

}  // namespace knotspan::sqp
