// The shared basis tables of the verdict's re-sampling grid (grid_basis.hpp): each entry is the basis
// BSplineBasis::evaluate computes at k / intervals, exactly; one table per basis and grid.
#include <gtest/gtest.h>

#include <stdexcept>
#include <tuple>
#include <vector>

#include "planner/problem/grid_basis.hpp"

namespace knotspan {
namespace {

TEST(GridBasis, EachEntryIsTheBasisAtItsGridPointExactly) {
  for (auto [p, K, n] :
       std::vector<std::tuple<int, int, int>>{{5, 16, 1100}, {3, 7, 40}, {4, 12, 1}, {5, 32, 2970}}) {
    const BSplineBasis basis(p, K);
    const auto table = grid_basis(basis, n);
    ASSERT_EQ(table->size(), static_cast<std::size_t>(n) + 1);
    EXPECT_EQ(table->front().u, 0.0);
    EXPECT_EQ(table->back().u, 1.0);
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      double b0[10], b1[10], b2[10];
      const int first = basis.evaluate(u, b0, b1, b2);
      const SampleBasis& b = (*table)[k];
      ASSERT_EQ(b.u, u);
      ASSERT_EQ(b.first, first);
      ASSERT_EQ(b.span, first);
      for (int r = 0; r <= p; ++r) {
        ASSERT_EQ(b.b0[r], b0[r]) << "k " << k << " r " << r;
        ASSERT_EQ(b.b1[r], b1[r]) << "k " << k << " r " << r;
        ASSERT_EQ(b.b2[r], b2[r]) << "k " << k << " r " << r;
      }
    }
  }
}

TEST(GridBasis, OneTablePerBasisAndGrid) {
  const auto a = grid_basis(BSplineBasis(5, 16), 1100);
  EXPECT_EQ(grid_basis(BSplineBasis(5, 16), 1100).get(), a.get());
  EXPECT_NE(grid_basis(BSplineBasis(5, 16), 1000).get(), a.get());
  EXPECT_NE(grid_basis(BSplineBasis(5, 17), 1100).get(), a.get());
  EXPECT_NE(grid_basis(BSplineBasis(4, 16), 1100).get(), a.get());
}

TEST(GridBasis, RejectsAnEmptyGrid) {
  EXPECT_THROW(grid_basis(BSplineBasis(5, 16), 0), std::invalid_argument);
}

}  // namespace
}  // namespace knotspan
