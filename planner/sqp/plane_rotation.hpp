#pragma once
// Plane (Givens) rotations: the inner loop of every active-set change of the dual active-set QP (qp.cpp).
// Rotating two columns of J is ~10 % of all instructions of a default-mode plan (callgrind, K = 16), so the
// column kernel is compiled twice on x86-64: for AVX2 and for the baseline ISA (SSE2), the one the CPU
// supports picked when the program loads. Both do the same multiplications and additions per element in the
// same order and neither contracts them into FMAs, so both give bit-identical results: a plan does not depend
// on the machine it was computed on, and the build stays portable (no -march).
#include <cmath>

namespace knotspan::sqp {

// (c, s) with c a + s b = h = sqrt(a² + b²) and c b − s a = 0; (1, 0) for a = b = 0. hypot's care for
// overflow is not needed here (normals are normalised, J is bounded by H's conditioning) and costs more
// than the rotation.
inline void givens(double a, double b, double& c, double& s) {
  const double h = std::sqrt(a * a + b * b);
  if (h == 0.0) {
    c = 1.0;
    s = 0.0;
  } else {
    c = a / h;
    s = b / h;
  }
}

// x ← c x + s y and y ← c y − s x, elementwise over n entries (x and y do not overlap).
void rotate_pair(double* x, double* y, int n, double c, double s);

}  // namespace knotspan::sqp
