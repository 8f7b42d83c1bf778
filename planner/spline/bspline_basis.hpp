#pragma once
// Clamped uniform B-spline basis on u in [0, 1]: knots, span lookup, and the p+1 non-zero basis functions
// with their first, second and third u-derivatives at any u.
#include <vector>

namespace knotspan {

// The highest degree a basis takes: its evaluation tables, and SampleBasis's (sample_basis.hpp), hold
// degree + 1 <= 10 values. A quintic (5) is what the planner uses; 9 leaves room for C^7 trajectories.
inline constexpr int kMaxSplineDegree = 9;

class BSplineBasis {
 public:
  // degree in [3, kMaxSplineDegree] (3: acceleration is continuous); num_control >= degree + 1.
  BSplineBasis(int degree, int num_control);

  int degree() const { return p_; }
  int num_control() const { return K_; }
  int num_spans() const { return K_ - p_; }
  const std::vector<double>& knots() const { return knots_; }

  // Greville abscissa of control point k: where it "sits" along u (the mean of its p interior knots).
  double greville(int k) const;

  // Index of the knot span holding u (u = 1 belongs to the last span). Clamps u to [0, 1].
  int span(double u) const;

  // Non-zero basis values at u: control points first .. first + degree. Each output holds degree + 1 values;
  // d1/d2/d3 may be null. Derivatives are with respect to u. The third derivative (jerk rows) is computed
  // only when d3 is given, and d1, d2 are the same bit for bit with or without it.
  int evaluate(double u, double* d0, double* d1, double* d2, double* d3 = nullptr) const;

 private:
  int p_, K_;
  std::vector<double> knots_;
};

}  // namespace knotspan
