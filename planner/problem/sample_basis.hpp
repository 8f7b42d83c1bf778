#pragma once
// The spline basis tabled at one sample point u: what every evaluation at u needs from the basis.
#include <Eigen/Core>
#include <array>

#include "planner/spline/bspline_basis.hpp"

namespace knotspan {

struct SampleBasis {
  double u = 0.0;
  int first = 0;  // first non-zero control point
  int span = 0;
  std::array<double, kMaxSplineDegree + 1> b0{}, b1{}, b2{},
      b3{};  // basis and u-derivatives for first .. first + p

  // sum over the non-zero basis functions of M(first + r, col) times b0, b1, b2 (value and u-derivatives of
  // the spline whose control points are column col of M).
  void combine(const Eigen::MatrixXd& M, int col, int degree, double& v0, double& v1, double& v2) const {
    v0 = v1 = v2 = 0.0;
    for (int r = 0; r <= degree; ++r) {
      const double c = M(first + r, col);
      v0 += c * b0[r];
      v1 += c * b1[r];
      v2 += c * b2[r];
    }
  }
  // The third u-derivative of that spline (jerk x T^3).
  double combine_third(const Eigen::MatrixXd& M, int col, int degree) const {
    double v3 = 0.0;
    for (int r = 0; r <= degree; ++r) v3 += M(first + r, col) * b3[r];
    return v3;
  }
};

// The table at u, from BSplineBasis::evaluate (bit for bit its values).
SampleBasis sample_basis(const BSplineBasis& basis, double u);

}  // namespace knotspan
