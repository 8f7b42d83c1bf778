#include "planner/spline/bspline_basis.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace knotspan {

namespace {
constexpr int kMaxDegree = kMaxSplineDegree;
}

BSplineBasis::BSplineBasis(int degree, int num_control) : p_(degree), K_(num_control) {
  if (degree < 3 || degree > kMaxDegree)
    throw std::invalid_argument("B-spline degree must be in [3, " + std::to_string(kMaxDegree) + "], got " +
                                std::to_string(degree));
  if (num_control < degree + 1)
    throw std::invalid_argument("B-spline needs at least degree + 1 = " + std::to_string(degree + 1) +
                                " control points, got " + std::to_string(num_control));
  const int spans = K_ - p_;
  knots_.assign(K_ + p_ + 1, 0.0);
  for (int i = 0; i <= spans; ++i) knots_[p_ + i] = static_cast<double>(i) / spans;
  for (int i = K_; i < K_ + p_ + 1; ++i) knots_[i] = 1.0;
}

double BSplineBasis::greville(int k) const {
  double g = 0.0;
  for (int i = 1; i <= p_; ++i) g += knots_[k + i];
  return g / p_;
}

int BSplineBasis::span(double u) const {
  const int spans = K_ - p_;
  if (!(u > 0.0)) return 0;
  if (u >= 1.0) return spans - 1;
  // Uniform knots: direct index, then correct for rounding at knot values.
  int s = std::min(static_cast<int>(u * spans), spans - 1);
  while (s > 0 && u < knots_[p_ + s]) --s;
  while (s < spans - 1 && u >= knots_[p_ + s + 1]) ++s;
  return s;
}

// Cox-de Boor with derivatives (the triangular-table method of Piegl & Tiller, The NURBS Book, sec. 2.5).
int BSplineBasis::evaluate(double u, double* d0, double* d1, double* d2, double* d3) const {
  u = std::clamp(u, 0.0, 1.0);
  const int s = span(u);
  const int k = s + p_;  // knot index with knots_[k] <= u < knots_[k+1]
  std::array<std::array<double, kMaxDegree + 1>, kMaxDegree + 1> ndu{};
  std::array<double, kMaxDegree + 1> left{}, right{};
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p_; ++j) {
    left[j] = u - knots_[k + 1 - j];
    right[j] = knots_[k + j] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p_; ++j) d0[j] = ndu[j][p_];
  if (!d1 && !d2 && !d3) return s;
  // Each order's row of the table depends only on the lower ones, so asking for the third changes nothing
  // in the first two.
  const int nd = d3 ? 3 : 2;
  std::array<std::array<double, kMaxDegree + 1>, 4> ders{};
  std::array<std::array<double, kMaxDegree + 1>, 2> a{};
  for (int r = 0; r <= p_; ++r) {
    int s1 = 0, s2 = 1;
    a[0].fill(0.0);
    a[1].fill(0.0);
    a[0][0] = 1.0;
    for (int kk = 1; kk <= nd; ++kk) {
      double d = 0.0;
      const int rk = r - kk, pk = p_ - kk;
      if (r >= kk) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = (rk >= -1) ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? kk - 1 : p_ - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][kk] = -a[s1][kk - 1] / ndu[pk + 1][r];
        d += a[s2][kk] * ndu[r][pk];
      }
      ders[kk][r] = d;
      std::swap(s1, s2);
    }
  }
  double factor = p_;
  for (int r = 0; r <= p_; ++r) ders[1][r] *= factor;
  factor *= (p_ - 1);
  for (int r = 0; r <= p_; ++r) ders[2][r] *= factor;
  factor *= (p_ - 2);
  if (d3)
    for (int r = 0; r <= p_; ++r) ders[3][r] *= factor;
  for (int j = 0; j <= p_; ++j) {
    if (d1) d1[j] = ders[1][j];
    if (d2) d2[j] = ders[2][j];
    if (d3) d3[j] = ders[3][j];
  }
  return s;
}

}  // namespace knotspan
