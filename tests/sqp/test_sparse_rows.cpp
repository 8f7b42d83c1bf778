// SparseRows, the form in which the Nlp hands its Jacobian rows to the SQP and the QP: entry by entry, from
// row-major or from column-major dense rows it must hold exactly the matrix's non-zeros with the same norms
// bit for bit (the QP's choices must not depend on which way the rows came), and every product must equal the
// dense one.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "planner/sqp/sparse_rows.hpp"

namespace knotspan::sqp {
namespace {

// Rows with a banded support (like a knot span's control points) plus the last column (like T), some of
// them all zero, some with exact zeros inside the support.
Eigen::MatrixXd banded(int m, int n, std::mt19937& rng) {
  std::normal_distribution<double> N(0.0, 1.0);
  std::uniform_int_distribution<int> start(0, n - 9);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < m; ++i) {
    if (i % 7 == 3) continue;  // a placeholder
    const int s = start(rng);
    for (int j = s; j < s + 8; ++j) A(i, j) = (j - s) % 5 == 2 ? 0.0 : N(rng);
    A(i, n - 1) = N(rng);
  }
  return A;
}

// Built entry by entry, as the Nlp's rows are (SampleRows pushes each row's support).
SparseRows built_by_rows(const Eigen::MatrixXd& A) {
  SparseRows S;
  S.reset(static_cast<int>(A.cols()));
  for (Eigen::Index i = 0; i < A.rows(); ++i) {
    for (Eigen::Index j = 0; j < A.cols(); ++j) S.push(static_cast<int>(j), A(i, j));
    S.end_row();
  }
  return S;
}

// From row-major rows (stride 1), as the baseline/spdup1 path hands its dense Jacobian over.
SparseRows from_row_major(const Eigen::MatrixXd& A) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R = A;
  SparseRows S;
  S.reset(static_cast<int>(A.cols()));
  for (Eigen::Index i = 0; i < A.rows(); ++i) S.append_dense_row(R.data() + i * A.cols(), 1);
  return S;
}

TEST(SparseRows, BuiltByRowsEqualsTheDenseConversionBitForBit) {
  std::mt19937 rng(3);
  const Eigen::MatrixXd A = banded(40, 30, rng);
  const SparseRows dense(A), rows = built_by_rows(A), row_major = from_row_major(A);
  ASSERT_EQ(rows.rows(), 40);
  ASSERT_EQ(rows.cols(), 30);
  EXPECT_EQ(rows.to_dense(), A);
  EXPECT_EQ(dense.to_dense(), A);  // column-major rows read with their stride
  EXPECT_EQ(row_major.to_dense(), A);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(30);
  int placeholders = 0;
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(rows.nonzeros(i), (A.row(i).array() != 0.0).count());
    EXPECT_EQ(rows.nonzeros(i), dense.nonzeros(i));
    EXPECT_EQ(rows.norm(i), dense.norm(i));
    EXPECT_EQ(rows.norm(i), row_major.norm(i));
    EXPECT_NEAR(rows.norm(i), A.row(i).norm(), 1e-14);
    EXPECT_EQ(rows.dot(i, v), dense.dot(i, v));
    EXPECT_NEAR(rows.dot(i, v), A.row(i).dot(v), 1e-13);
    placeholders += rows.nonzeros(i) == 0;
  }
  EXPECT_EQ(placeholders, 6);
}

TEST(SparseRows, ProductsEqualTheDenseOnes) {
  std::mt19937 rng(4);
  const Eigen::MatrixXd A = banded(25, 20, rng);
  const SparseRows S = built_by_rows(A);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(20), w = Eigen::VectorXd::Random(25);
  EXPECT_LT((S.times(v) - A * v).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((S.transpose_times(w) - A.transpose() * w).cwiseAbs().maxCoeff(), 1e-13);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Random(20, 20);
  Eigen::VectorXd out;
  for (int i = 0; i < 25; ++i) {
    S.transpose_times_row(M, i, out);
    EXPECT_LT((out - M.transpose() * A.row(i).transpose()).cwiseAbs().maxCoeff(), 1e-13);
  }
  EXPECT_TRUE(S.all_finite());
  Eigen::MatrixXd bad = A;
  bad(1, 19) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(built_by_rows(bad).all_finite());
}

TEST(SparseRows, RowDifferenceIsTheDenseDifferenceElementByElement) {
  // Two linearisations of the same rows with different supports (a sample whose span moved is not a
  // case, but entries that became exactly zero are).
  std::mt19937 rng(5);
  const Eigen::MatrixXd A = banded(12, 16, rng), B = banded(12, 16, rng);
  const SparseRows SA = built_by_rows(A), SB = built_by_rows(B);
  for (int i = 0; i < 12; ++i) {
    const int k = 11 - i;
    Eigen::VectorXd dense = Eigen::VectorXd::LinSpaced(16, -1.0, 1.0), sparse = dense;
    dense += 0.7 * (A.row(i) - B.row(k)).transpose();
    SA.add_row_difference(i, SB, k, 0.7, sparse);
    EXPECT_EQ(sparse, dense) << "row " << i;  // bit for bit: the curvature pairs must not change
  }
}

// Elastic mode's slacks: row i gets its coefficient in the column of its group, none where it has no group.
TEST(SparseRows, WithColumnsPutsEachRowsCoefficientInItsGroupsColumn) {
  std::mt19937 rng(7);
  Eigen::MatrixXd A = banded(14, 10, rng);
  A.row(5).setZero();  // a placeholder in group 0: it must get no slack entry
  const SparseRows S = built_by_rows(A);
  const Eigen::VectorXd coefficient = Eigen::VectorXd::LinSpaced(14, -2.0, -1.0);
  std::vector<int> group(14);
  for (int i = 0; i < 14; ++i) group[i] = i % 4 - 1;  // -1, 0, 1, 2, -1, ...
  const SparseRows E = S.with_columns(3, group, coefficient);
  ASSERT_EQ(E.cols(), 13);
  Eigen::MatrixXd want = Eigen::MatrixXd::Zero(14, 13);
  want.leftCols(10) = A;
  for (int i = 0; i < 14; ++i)
    if (group[i] >= 0 && S.nonzeros(i) > 0) want(i, 10 + group[i]) = coefficient[i];
  EXPECT_EQ(E.to_dense(), want);  // placeholders (rows without entries) stay placeholders
  const SparseRows D(want);
  for (int i = 0; i < 14; ++i) EXPECT_EQ(E.norm(i), D.norm(i));
}

}  // namespace
}  // namespace knotspan::sqp
