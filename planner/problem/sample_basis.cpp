#include "planner/problem/sample_basis.hpp"

namespace knotspan {

SampleBasis sample_basis(const BSplineBasis& basis, double u) {
  SampleBasis b;
  b.u = u;
  b.first = basis.evaluate(u, b.b0.data(), b.b1.data(), b.b2.data(), b.b3.data());
  b.span = b.first;  // for a clamped basis the span index equals the first non-zero control point
  return b;
}

}  // namespace knotspan
