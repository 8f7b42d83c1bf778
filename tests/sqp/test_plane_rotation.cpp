// The plane-rotation kernel of the QP: the dispatched clone (AVX2 where the CPU has it) computes exactly what
// plain scalar arithmetic computes, so a plan does not depend on the machine; and givens() annihilates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "planner/sqp/plane_rotation.hpp"

namespace knotspan::sqp {
namespace {

// One element at a time through volatile operands, so the compiler can neither vectorise nor contract it.
void scalar_rotation(std::vector<double>& x, std::vector<double>& y, double c, double s) {
  for (std::size_t r = 0; r < x.size(); ++r) {
    volatile double a = x[r], b = y[r];
    volatile double ca = c * a, sb = s * b, cb = c * b, sa = s * a;
    x[r] = ca + sb;
    y[r] = cb - sa;
  }
}

TEST(PlaneRotation, KernelIsBitIdenticalToScalarArithmetic) {
  std::mt19937 rng(5);
  std::normal_distribution<double> v(0.0, 1.0);
  // Lengths around the vector widths and the QP's sizes (61 variables at K = 16, 157 at K = 32).
  for (int n : {1, 2, 3, 4, 5, 7, 8, 9, 16, 31, 61, 62, 157}) {
    std::vector<double> x(n), y(n);
    for (int r = 0; r < n; ++r) {
      x[r] = v(rng) * std::exp(3.0 * v(rng));
      y[r] = v(rng) * std::exp(3.0 * v(rng));
    }
    double c, s;
    givens(v(rng), v(rng), c, s);
    std::vector<double> xs = x, ys = y;
    rotate_pair(x.data(), y.data(), n, c, s);
    scalar_rotation(xs, ys, c, s);
    for (int r = 0; r < n; ++r) {
      EXPECT_EQ(x[r], xs[r]) << "n " << n << " entry " << r;
      EXPECT_EQ(y[r], ys[r]) << "n " << n << " entry " << r;
    }
  }
}

TEST(PlaneRotation, GivensAnnihilatesTheSecondEntry) {
  std::mt19937 rng(6);
  std::normal_distribution<double> v(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = v(rng) * std::exp(4.0 * v(rng)), b = v(rng) * std::exp(4.0 * v(rng));
    double c, s;
    givens(a, b, c, s);
    const double h = std::hypot(a, b);
    EXPECT_NEAR(c * c + s * s, 1.0, 1e-15);
    EXPECT_NEAR(c * a + s * b, h, 1e-15 * h);
    EXPECT_NEAR(c * b - s * a, 0.0, 1e-15 * h);
  }
  double c, s;
  givens(0.0, 0.0, c, s);
  EXPECT_EQ(c, 1.0);
  EXPECT_EQ(s, 0.0);
}

}  // namespace
}  // namespace knotspan::sqp
