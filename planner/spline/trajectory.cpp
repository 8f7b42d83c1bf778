#include "planner/spline/trajectory.hpp"

#include <algorithm>
#include <array>

namespace knotspan {

double SplineTrajectory::u_at(double t) const {
  return std::clamp(t / duration, 0.0, 1.0);
}

void SplineTrajectory::evaluate(double t, double* q, double* qd, double* qdd) const {
  std::array<double, 10> b0{}, b1{}, b2{};
  const int first = basis.evaluate(u_at(t), b0.data(), b1.data(), b2.data());
  evaluate_basis(first, b0.data(), b1.data(), b2.data(), q, qd, qdd);
}

void SplineTrajectory::evaluate_basis(int first, const double* b0, const double* b1, const double* b2,
                                      double* q, double* qd, double* qdd) const {
  const double T = duration;
  for (int j = 0; j < dof(); ++j) {
    double v0 = 0, v1 = 0, v2 = 0;
    for (int r = 0; r <= basis.degree(); ++r) {
      const double c = control(first + r, j);
      v0 += c * b0[r];
      v1 += c * b1[r];
      v2 += c * b2[r];
    }
    if (q) q[j] = v0;
    if (qd) qd[j] = v1 / T;
    if (qdd) qdd[j] = v2 / (T * T);
  }
}

void SplineTrajectory::evaluate_jerk(double t, double* qddd) const {
  std::array<double, 10> b0{}, b3{};
  const int first = basis.evaluate(u_at(t), b0.data(), nullptr, nullptr, b3.data());
  evaluate_jerk_basis(first, b3.data(), qddd);
}

void SplineTrajectory::evaluate_jerk_basis(int first, const double* b3, double* qddd) const {
  const double T = duration, inv_t3 = 1.0 / (T * T * T);
  for (int j = 0; j < dof(); ++j) {
    double v3 = 0;
    for (int r = 0; r <= basis.degree(); ++r) v3 += control(first + r, j) * b3[r];
    qddd[j] = v3 * inv_t3;
  }
}

BoundaryControl boundary_control(const BSplineBasis& basis, const BoundaryState& s, const BoundaryState& g,
                                 double T) {
  const int n = static_cast<int>(s.q.size());
  const int p = basis.degree();
  BoundaryControl out;
  out.value.resize(6, n);
  out.d_dT.resize(6, n);
  std::array<double, 10> a0{}, a1{}, a2{}, e0{}, e1{}, e2{};
  basis.evaluate(0.0, a0.data(), a1.data(), a2.data());
  basis.evaluate(1.0, e0.data(), e1.data(), e2.data());
  for (int j = 0; j < n; ++j) {
    // Start: q(0) = c0, q'(0) = a1[0] c0 + a1[1] c1, q''(0) = a2[0] c0 + a2[1] c1 + a2[2] c2.
    const double c0 = s.q[j];
    const double c1 = (T * s.qd[j] - a1[0] * c0) / a1[1];
    const double c2 = (T * T * s.qdd[j] - a2[0] * c0 - a2[1] * c1) / a2[2];
    const double dc1 = s.qd[j] / a1[1];
    const double dc2 = (2.0 * T * s.qdd[j] - a2[1] * dc1) / a2[2];
    out.value.col(j) << c0, c1, c2, 0, 0, 0;
    out.d_dT.col(j) << 0, dc1, dc2, 0, 0, 0;
    // End: local indices p, p-1, p-2 are c_{K-1}, c_{K-2}, c_{K-3}.
    const double cl = g.q[j];
    const double cm = (T * g.qd[j] - e1[p] * cl) / e1[p - 1];
    const double cn = (T * T * g.qdd[j] - e2[p] * cl - e2[p - 1] * cm) / e2[p - 2];
    const double dcm = g.qd[j] / e1[p - 1];
    const double dcn = (2.0 * T * g.qdd[j] - e2[p - 1] * dcm) / e2[p - 2];
    out.value(3, j) = cn;
    out.value(4, j) = cm;
    out.value(5, j) = cl;
    out.d_dT(3, j) = dcn;
    out.d_dT(4, j) = dcm;
    out.d_dT(5, j) = 0.0;
  }
  return out;
}

}  // namespace knotspan
