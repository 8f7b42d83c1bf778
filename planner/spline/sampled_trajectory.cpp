#include "planner/spline/sampled_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace knotspan {

Eigen::MatrixXd finite_difference(const std::vector<double>& t, const Eigen::MatrixXd& f) {
  const int m = static_cast<int>(t.size());
  Eigen::MatrixXd d(f.rows(), f.cols());
  if (m == 2) {
    d.row(0) = d.row(1) = (f.row(1) - f.row(0)) / (t[1] - t[0]);
    return d;
  }
  // Derivative at t[c] of the quadratic through samples a, a+1, a+2.
  auto three_point = [&](int a, int c) {
    const double h1 = t[a + 1] - t[a], h2 = t[a + 2] - t[a + 1];
    const double x = t[c] - t[a + 1];  // -h1, 0 or h2
    // Lagrange basis derivatives at x (node 1 at 0).
    const double w0 = (2.0 * x - h2) / (h1 * (h1 + h2));
    const double w1 = -(2.0 * x + h1 - h2) / (h1 * h2);
    const double w2 = (2.0 * x + h1) / (h2 * (h1 + h2));
    return (w0 * f.row(a) + w1 * f.row(a + 1) + w2 * f.row(a + 2)).eval();
  };
  d.row(0) = three_point(0, 0);
  for (int i = 1; i < m - 1; ++i) d.row(i) = three_point(i - 1, i);
  d.row(m - 1) = three_point(m - 3, m - 1);
  return d;
}

SampledTrajectory::SampledTrajectory(std::vector<double> times, Eigen::MatrixXd q, Eigen::MatrixXd qd,
                                     Eigen::MatrixXd qdd)
    : t_(std::move(times)), q_(std::move(q)) {
  const int m = static_cast<int>(t_.size());
  if (m < 2) throw std::invalid_argument("a sampled trajectory needs at least 2 samples");
  if (q_.rows() != m || q_.cols() < 1) throw std::invalid_argument("positions do not match the sample times");
  for (int i = 0; i < m; ++i) {
    if (!std::isfinite(t_[i])) throw std::invalid_argument("sample time is not finite");
    if (i > 0 && !(t_[i] > t_[i - 1])) throw std::invalid_argument("sample times must increase strictly");
  }
  offset_ = t_[0];
  for (double& t : t_) t -= offset_;
  auto check_shape = [&](const Eigen::MatrixXd& x) {
    if (x.size() != 0 && (x.rows() != m || x.cols() != q_.cols()))
      throw std::invalid_argument("derivative samples do not match the positions");
  };
  check_shape(qd);
  check_shape(qdd);
  velocities_given_ = qd.size() != 0;
  accelerations_given_ = qdd.size() != 0;
  qd_ = velocities_given_ ? std::move(qd) : finite_difference(t_, q_);
  qdd_ = accelerations_given_ ? std::move(qdd) : finite_difference(t_, qd_);
}

void SampledTrajectory::evaluate(double t, double* q, double* qd, double* qdd) const {
  const double tc = std::clamp(t, 0.0, t_.back());
  // Segment [t_i, t_i+1] holding tc; the last segment includes its end.
  const int i = std::clamp(static_cast<int>(std::upper_bound(t_.begin(), t_.end(), tc) - t_.begin()) - 1, 0,
                           static_cast<int>(t_.size()) - 2);
  const double h = t_[i + 1] - t_[i], s = (tc - t_[i]) / h;
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  // Quintic Hermite basis on s in [0, 1] for p0, h v0, h^2 a0, h^2 a1, h v1, p1, and its s-derivatives.
  const double b[6] = {1 - 10 * s3 + 15 * s4 - 6 * s5,    s - 6 * s3 + 8 * s4 - 3 * s5,
                       0.5 * (s2 - 3 * s3 + 3 * s4 - s5), 0.5 * (s3 - 2 * s4 + s5),
                       -4 * s3 + 7 * s4 - 3 * s5,         10 * s3 - 15 * s4 + 6 * s5};
  const double d1[6] = {-30 * s2 + 60 * s3 - 30 * s4,
                        1 - 18 * s2 + 32 * s3 - 15 * s4,
                        0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4),
                        0.5 * (3 * s2 - 8 * s3 + 5 * s4),
                        -12 * s2 + 28 * s3 - 15 * s4,
                        30 * s2 - 60 * s3 + 30 * s4};
  const double d2[6] = {
      -60 * s + 180 * s2 - 120 * s3,     -36 * s + 96 * s2 - 60 * s3, 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3),
      0.5 * (6 * s - 24 * s2 + 20 * s3), -24 * s + 84 * s2 - 60 * s3, 60 * s - 180 * s2 + 120 * s3};
  for (int j = 0; j < dof(); ++j) {
    const double c[6] = {q_(i, j),          h * qd_(i, j), h * h * qdd_(i, j), h * h * qdd_(i + 1, j),
                         h * qd_(i + 1, j), q_(i + 1, j)};
    double v0 = 0, v1 = 0, v2 = 0;
    for (int k = 0; k < 6; ++k) {
      v0 += b[k] * c[k];
      v1 += d1[k] * c[k];
      v2 += d2[k] * c[k];
    }
    if (q) q[j] = v0;
    if (qd) qd[j] = v1 / h;
    if (qdd) qdd[j] = v2 / (h * h);
  }
}

}  // namespace knotspan
