#include "planner/robot/robust_torque.hpp"

#include <array>
#include <unsupported/Eigen/AutoDiff>

#include "planner/geometry/axis_rotation.hpp"
#include "planner/robot/robot_model.hpp"

namespace knotspan {

namespace {

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;

constexpr int kP = kInertialParameters;
using Row = std::array<double, kP * kMaxJoints>;
using Rows = std::array<Row, kMaxJoints>;

// The six second-moment components' (row, column), InertialParameters' order.
constexpr int kRow[6] = {0, 1, 2, 0, 0, 1}, kCol[6] = {0, 1, 2, 1, 2, 2};

// Calls visit(i, b, k, Y_i,(10 b + k)) for every entry of the regressor that can be nonzero (b >= i). The
// forward pass is RNEA's (dynamics.cpp); body b's wrench about its origin is linear in its parameters,
// f = m a + dw x mc + w x (w x mc), n = I dw + w x (I w) + mc x a, and joint i feels it through its unit twist
// (omega, v) expressed in body b's frame: tau_i += omega . n + v . f.
template <class S, class Visit>
void visit_regressor(const RobotModel& model, const M3<S>* R, const S* qd, const S* qdd, Visit&& visit) {
  const int n = model.dof();
  std::array<std::array<V3<S>, kP>, kMaxJoints> F, N;
  V3<S> w_prev = V3<S>::Zero(), dw_prev = V3<S>::Zero();
  V3<S> a_prev = (-(model.base_pose.linear().transpose() * model.gravity)).cast<S>();
  for (int b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    const M3<S> Rt = R[b].transpose();
    const V3<S> r = body.origin_translation.cast<S>(), axis = body.axis.cast<S>();
    const V3<S> w_in = Rt * w_prev;
    const V3<S> w = w_in + axis * qd[b];
    const V3<S> dw = Rt * dw_prev + axis * qdd[b] + w_in.cross(axis * qd[b]);
    const V3<S> a = Rt * (a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r)));
    F[b][0] = a;
    N[b][0].setZero();
    for (int k = 0; k < 3; ++k) {
      const V3<S> e = V3<S>::Unit(k);
      F[b][1 + k] = dw.cross(e) + w.cross(w.cross(e));
      N[b][1 + k] = e.cross(a);
    }
    for (int k = 0; k < 6; ++k) {
      // E v for the symmetric basis matrix E of component k.
      const auto apply = [&](const V3<S>& v) {
        V3<S> out = V3<S>::Zero();
        out[kRow[k]] = v[kCol[k]];
        if (kRow[k] != kCol[k]) out[kCol[k]] = v[kRow[k]];
        return out;
      };
      F[b][4 + k].setZero();
      N[b][4 + k] = apply(dw) + w.cross(apply(w));
    }
    w_prev = w;
    dw_prev = dw;
    a_prev = a;
  }
  for (int i = 0; i < n; ++i) {
    V3<S> omega = model.bodies[i].axis.cast<S>(), v = V3<S>::Zero();  // the axis passes the joint origin
    for (int b = i; b < n; ++b) {
      if (b > i) {
        const M3<S> Rt = R[b].transpose();
        v = Rt * (v + omega.cross(model.bodies[b].origin_translation.cast<S>()));
        omega = Rt * omega;
      }
      // The mass moves f only, the second moments n only (F[b][4..9] and N[b][0] are zero).
      visit(i, b, 0, S(v.dot(F[b][0])));
      for (int k = 1; k < 4; ++k) visit(i, b, k, S(omega.dot(N[b][k]) + v.dot(F[b][k])));
      for (int k = 4; k < kP; ++k) visit(i, b, k, S(omega.dot(N[b][k])));
    }
  }
}

void rotations(const RobotModel& model, const double* q, Eigen::Matrix3d* R) {
  for (int i = 0; i < model.dof(); ++i)
    R[i] = model.bodies[i].origin_rotation * axis_rotation(model.bodies[i].axis, q[i]);
}

void regressor_rows(const RobotModel& model, const Eigen::Matrix3d* R, const double* qd, const double* qdd,
                    Rows& Y) {
  for (int i = 0; i < model.dof(); ++i) Y[i].fill(0.0);
  visit_regressor<double>(model, R, qd, qdd, [&](int i, int b, int k, double y) { Y[i][kP * b + k] = y; });
}

double sign_or_plus(double x) { return x < 0.0 ? -1.0 : 1.0; }

// Per joint i the signed worst value and, when asked for, the vertex pi_c + sign(tau_c,i) sign(Y_i.) delta that
// attains it (rows of `vertex`).
void worst_vertices(const RobotModel& model, const RobustSet& set, const Rows& Y, Rows* vertex, double* value) {
  const int n = model.dof();
  for (int i = 0; i < n; ++i) {
    double centre = 0.0, radius = 0.0;
    for (int b = i; b < n; ++b)
      for (int k = 0; k < kP; ++k) {
        centre += Y[i][kP * b + k] * set.centre[b][k];
        radius += std::abs(Y[i][kP * b + k]) * set.half_width[b][k];
      }
    const double s = sign_or_plus(centre);
    value[i] = centre + s * radius;
    if (!vertex) continue;
    Row& v = (*vertex)[i];
    v.fill(0.0);
    for (int b = i; b < n; ++b)
      for (int k = 0; k < kP; ++k)
        v[kP * b + k] = set.centre[b][k] + s * sign_or_plus(Y[i][kP * b + k]) * set.half_width[b][k];
  }
}

}  // namespace

void torque_regressor(const RobotModel& model, const double* q, const double* qd, const double* qdd,
                      Eigen::MatrixXd& Y) {
  const int n = model.dof();
  std::array<Eigen::Matrix3d, kMaxJoints> R;
  rotations(model, q, R.data());
  Y.setZero(n, kP * n);
  visit_regressor<double>(model, R.data(), qd, qdd, [&](int i, int b, int k, double y) { Y(i, kP * b + k) = y; });
}

void robust_torques(const RobotModel& model, const RobustSet& set, const Eigen::Matrix3d* R, const double* qd,
                    const double* qdd, double* tau) {
  Rows Y;
  regressor_rows(model, R, qd, qdd, Y);
  worst_vertices(model, set, Y, nullptr, tau);
}

void robust_torques(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                    const double* qdd, double* tau) {
  std::array<Eigen::Matrix3d, kMaxJoints> R;
  rotations(model, q, R.data());
  robust_torques(model, set, R.data(), qd, qdd, tau);
}

void robust_torque_derivatives(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                               const double* qdd, double* tau, JointMatrix& dq, JointMatrix& dqd,
                               JointMatrix& dqdd) {
  const int n = model.dof();
  Rows Y, vertex;
  std::array<Eigen::Matrix3d, kMaxJoints> R;
  rotations(model, q, R.data());
  regressor_rows(model, R.data(), qd, qdd, Y);
  worst_vertices(model, set, Y, &vertex, tau);
  // RNEA at each joint's vertex, differentiated forward in (q, qd, qdd) as dynamics_derivatives.cpp does.
  constexpr int kDirections = 3 * kMaxJoints;
  using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, kDirections, 1>>;
  const auto variable = [](double value, int direction) {
    Eigen::Matrix<double, kDirections, 1> d = Eigen::Matrix<double, kDirections, 1>::Zero();
    d[direction] = 1.0;
    return Scalar(value, d);
  };
  std::array<M3<Scalar>, kMaxJoints> Rs;
  std::array<Scalar, kMaxJoints> qds, qdds, out;
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    Rs[i] = b.origin_rotation.cast<Scalar>() * axis_rotation(b.axis, variable(q[i], i));
    qds[i] = variable(qd[i], kMaxJoints + i);
    qdds[i] = variable(qdd[i], 2 * kMaxJoints + i);
    out[i] = Scalar(0.0, Eigen::Matrix<double, kDirections, 1>::Zero());
  }
  visit_regressor<Scalar>(model, Rs.data(), qds.data(), qdds.data(),
                          [&](int i, int b, int k, const Scalar& y) { out[i] += y * vertex[i][kP * b + k]; });
  dq.resize(n, n);
  dqd.resize(n, n);
  dqdd.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      dq(i, j) = out[i].derivatives()[j];
      dqd(i, j) = out[i].derivatives()[kMaxJoints + j];
      dqdd(i, j) = out[i].derivatives()[2 * kMaxJoints + j];
    }
}

void robust_torque_rates(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                         const double* qdd, const double* qddd, double* rate, JointMatrix* mass) {
  const int n = model.dof();
  // One forward derivative along the motion: q' = qd, qd' = qdd, qdd' = qddd, so Y's derivative is dY/dt.
  using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const auto along = [](double value, double rate_of_change) {
    return Scalar(value, Eigen::Matrix<double, 1, 1>(rate_of_change));
  };
  std::array<M3<Scalar>, kMaxJoints> Rs;
  std::array<Scalar, kMaxJoints> qds, qdds;
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    Rs[i] = b.origin_rotation.cast<Scalar>() * axis_rotation(b.axis, along(q[i], qd[i]));
    qds[i] = along(qd[i], qdd[i]);
    qdds[i] = along(qdd[i], qddd[i]);
  }
  Rows dY, vertex;
  for (int i = 0; i < n; ++i) dY[i].fill(0.0);
  visit_regressor<Scalar>(model, Rs.data(), qds.data(), qdds.data(),
                          [&](int i, int b, int k, const Scalar& y) { dY[i][kP * b + k] = y.derivatives()[0]; });
  worst_vertices(model, set, dY, mass ? &vertex : nullptr, rate);
  if (!mass) return;
  // d(rate)/d(qddd) = d tau/d qdd at the vertex: Y is affine in qdd, so a unit qdd_j less none gives column j.
  std::array<Eigen::Matrix3d, kMaxJoints> R;
  rotations(model, q, R.data());
  std::array<double, kMaxJoints> zero{}, unit{};
  Rows Y0, Yj;
  regressor_rows(model, R.data(), zero.data(), zero.data(), Y0);
  mass->resize(n, n);
  for (int j = 0; j < n; ++j) {
    unit.fill(0.0);
    unit[j] = 1.0;
    regressor_rows(model, R.data(), zero.data(), unit.data(), Yj);
    for (int i = 0; i < n; ++i) {
      double m = 0.0;
      for (int c = kP * i; c < kP * n; ++c) m += (Yj[i][c] - Y0[i][c]) * vertex[i][c];
      (*mass)(i, j) = m;
    }
  }
}

}  // namespace knotspan
