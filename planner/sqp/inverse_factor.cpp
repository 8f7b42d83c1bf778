#include "planner/sqp/inverse_factor.hpp"

#include <cmath>

namespace knotspan::sqp {

bool inverse_cholesky_factor(const Eigen::MatrixXd& H, Eigen::MatrixXd& J) {
  const Eigen::Index n = H.rows();
  // Left-looking Cholesky by columns, as column updates: L(j:, j) −= L(j, k) L(j:, k) for k < j. Every inner
  // loop runs down contiguous columns (column-major), which the compiler vectorises; Eigen's block products
  // at this size (n = 61 at K = 16) spent more instructions on dispatch than on arithmetic.
  Eigen::MatrixXd L = H;
  double* l = L.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    double* __restrict lj = l + j * n;
    Eigen::Index k = 0;
    // Four columns per pass: one load and store of L(j:, j) per four updates.
    for (; k + 4 <= j; k += 4) {
      const double *__restrict l0 = l + k * n, *__restrict l1 = l0 + n, *__restrict l2 = l1 + n,
                                *__restrict l3 = l2 + n;
      const double a0 = l0[j], a1 = l1[j], a2 = l2[j], a3 = l3[j];
      if (a0 == 0.0 && a1 == 0.0 && a2 == 0.0 && a3 == 0.0) continue;  // B is sparse: L has zero runs
      for (Eigen::Index i = j; i < n; ++i) lj[i] -= (a0 * l0[i] + a1 * l1[i]) + (a2 * l2[i] + a3 * l3[i]);
    }
    for (; k < j; ++k) {
      const double* __restrict lk = l + k * n;
      const double a = lk[j];
      if (a == 0.0) continue;
      for (Eigen::Index i = j; i < n; ++i) lj[i] -= a * lk[i];
    }
    const double d = lj[j];
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    const double inv = 1.0 / std::sqrt(d);
    for (Eigen::Index i = j; i < n; ++i) lj[i] *= inv;
  }
  // J = U⁻¹ with U = Lᵀ upper triangular: column j is −(Σ_{k<j} U(k, j) J(0:k, k)) / U(j, j) above the
  // diagonal and 1 / U(j, j) on it; again column updates over the triangle only (the identity's zeros are
  // never touched), n³/6 multiply-adds.
  J.setZero(n, n);
  double* jm = J.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    double* __restrict jj = jm + j * n;
    // Columns k..k+3 of J are non-zero in rows 0..k+3: rows 0..k take all four, the rest their triangle.
    Eigen::Index k = 0;
    for (; k + 4 <= j; k += 4) {
      const double u0 = l[k * n + j], u1 = l[(k + 1) * n + j], u2 = l[(k + 2) * n + j],
                   u3 = l[(k + 3) * n + j];  // U(k, j) = L(j, k)
      if (u0 == 0.0 && u1 == 0.0 && u2 == 0.0 && u3 == 0.0) continue;
      const double *__restrict j0 = jm + k * n, *__restrict j1 = j0 + n, *__restrict j2 = j1 + n,
                                *__restrict j3 = j2 + n;
      for (Eigen::Index i = 0; i <= k; ++i) jj[i] += (u0 * j0[i] + u1 * j1[i]) + (u2 * j2[i] + u3 * j3[i]);
      jj[k + 1] += u1 * j1[k + 1] + u2 * j2[k + 1] + u3 * j3[k + 1];
      jj[k + 2] += u2 * j2[k + 2] + u3 * j3[k + 2];
      jj[k + 3] += u3 * j3[k + 3];
    }
    for (; k < j; ++k) {
      const double u = l[k * n + j];
      if (u == 0.0) continue;
      const double* __restrict jk = jm + k * n;
      for (Eigen::Index i = 0; i <= k; ++i) jj[i] += u * jk[i];
    }
    const double ujj = l[j * n + j];
    const double inv = 1.0 / ujj;
    for (Eigen::Index i = 0; i < j; ++i) jj[i] *= -inv;
    jj[j] = inv;
  }
  return true;
}

}  // namespace knotspan::sqp
