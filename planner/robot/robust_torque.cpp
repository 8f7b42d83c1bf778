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

// Body b's motion in its own frame (RNEA's forward pass, dynamics.cpp): angular velocity w, angular
// acceleration dw and origin acceleration a (gravity as a base acceleration).
template <class S>
struct BodyMotion {
  V3<S> w, dw, a;
};

template <class S>
void body_motions(const RobotModel& model, const M3<S>* R, const S* qd, const S* qdd, BodyMotion<S>* out) {
  V3<S> w_prev = V3<S>::Zero(), dw_prev = V3<S>::Zero();
  V3<S> a_prev = (-(model.base_pose.linear().transpose() * model.gravity)).cast<S>();
  for (int b = 0; b < model.dof(); ++b) {
    const Body& body = model.bodies[b];
    const M3<S> Rt = R[b].transpose();
    const V3<S> r = body.origin_translation.cast<S>(), axis = body.axis.cast<S>();
    const V3<S> w_in = Rt * w_prev;
    BodyMotion<S>& m = out[b];
    m.w = w_in + axis * qd[b];
    m.dw = Rt * dw_prev + axis * qdd[b] + w_in.cross(axis * qd[b]);
    m.a = Rt * (a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r)));
    w_prev = m.w;
    dw_prev = m.dw;
    a_prev = m.a;
  }
}

// The ten regressor entries Y_i,(10 b + k) of one (joint i, body b) pair from joint i's unit twist (omega, v)
// expressed at body b's origin in its axes. Body b's wrench about its origin is linear in its parameters,
// f = m a + dw x mc + w x (w x mc), n = I dw + w x (I w) + mc x a, and joint i feels omega . n + v . f; the
// triple products are regrouped so that each parameter's coefficient is one closed form:
//   m:   v . a
//   mc:  v x dw + (v x w) x w + a x omega
//   I:   omega^T E dw + u^T E w with u = omega x w, E the symmetric basis matrix of the component.
template <class S>
void pair_regressor(const V3<S>& omega, const V3<S>& v, const BodyMotion<S>& m, S* y) {
  y[0] = v.dot(m.a);
  const V3<S> first = v.cross(m.dw) + v.cross(m.w).cross(m.w) + m.a.cross(omega);
  y[1] = first[0];
  y[2] = first[1];
  y[3] = first[2];
  const V3<S> u = omega.cross(m.w);
  for (int k = 0; k < 3; ++k) y[4 + k] = omega[k] * m.dw[k] + u[k] * m.w[k];
  for (int k = 3; k < 6; ++k) {
    const int r = kRow[k], c = kCol[k];
    y[4 + k] = omega[r] * m.dw[c] + omega[c] * m.dw[r] + u[r] * m.w[c] + u[c] * m.w[r];
  }
}

// Calls visit(i, b, y) with y the ten entries Y_i,(10 b + k) for every pair that can be nonzero (b >= i): joint
// i's unit twist is carried out along the chain, one motion per body shared by every joint.
template <class S, class Visit>
void visit_regressor(const RobotModel& model, const M3<S>* R, const S* qd, const S* qdd, Visit&& visit) {
  const int n = model.dof();
  std::array<BodyMotion<S>, kMaxJoints> motion;
  body_motions(model, R, qd, qdd, motion.data());
  std::array<S, kP> y;
  for (int i = 0; i < n; ++i) {
    V3<S> omega = model.bodies[i].axis.cast<S>(), v = V3<S>::Zero();  // the axis passes the joint origin
    for (int b = i; b < n; ++b) {
      if (b > i) {
        const M3<S> Rt = R[b].transpose();
        v = Rt * (v + omega.cross(model.bodies[b].origin_translation.cast<S>()));
        omega = Rt * omega;
      }
      pair_regressor(omega, v, motion[b], y.data());
      visit(i, b, y.data());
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
  visit_regressor<double>(model, R, qd, qdd, [&](int i, int b, const double* y) {
    for (int k = 0; k < kP; ++k) Y[i][kP * b + k] = y[k];
  });
}

// The entries past the robot's joints are never read; set so that the compiler can see every array is.
template <class S>
void fill_unused_joints(int n, std::array<M3<S>, kMaxJoints>& R, std::array<S, kMaxJoints>& qd,
                        std::array<S, kMaxJoints>& qdd) {
  for (int i = n; i < kMaxJoints; ++i) {
    R[i].setZero();
    qd[i] = qdd[i] = S(0.0);
  }
}

double sign_or_plus(double x) { return x < 0.0 ? -1.0 : 1.0; }

// The joint's drive (armature qdd + viscous qd, as rnea adds it): no inertial parameter of the box scales it,
// so it shifts the centre of every plant's torque alike and the worst case is |centre + drive| + radius.
template <class S>
S drive_torque(const Body& b, const S& qd, const S& qdd) {
  return S(b.drive.armature_kgm2 * qdd + b.drive.viscous_nms * qd);
}

// Per joint i the signed worst value and, when asked for, the vertex pi_c + sign(tau_c,i) sign(Y_i.) delta that
// attains it (rows of `vertex`).
void worst_vertices(const RobotModel& model, const RobustSet& set, const Rows& Y, const double* offset, Rows* vertex,
                    double* value) {
  const int n = model.dof();
  for (int i = 0; i < n; ++i) {
    double centre = offset[i], radius = 0.0;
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
  visit_regressor<double>(model, R.data(), qd, qdd, [&](int i, int b, const double* y) {
    for (int k = 0; k < kP; ++k) Y(i, kP * b + k) = y[k];
  });
}

void robust_torques(const RobotModel& model, const RobustSet& set, const Eigen::Matrix3d* R, const double* qd,
                    const double* qdd, double* tau) {
  // Centre and radius summed as the regressor's entries come, nothing stored (the value rows and every
  // finite difference of them take this path).
  std::array<double, kMaxJoints> centre{}, radius{};
  visit_regressor<double>(model, R, qd, qdd, [&](int i, int b, const double* y) {
    const InertialParameters& c = set.centre[b];
    const InertialParameters& w = set.half_width[b];
    for (int k = 0; k < kP; ++k) {
      centre[i] += y[k] * c[k];
      radius[i] += std::abs(y[k]) * w[k];
    }
  });
  for (int i = 0; i < model.dof(); ++i) {
    centre[i] += drive_torque(model.bodies[i], qd[i], qdd[i]);
    tau[i] = centre[i] + sign_or_plus(centre[i]) * radius[i];
  }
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
  // One pass differentiated forward in (q, qd, qdd), as dynamics_derivatives.cpp does. The value part of each
  // entry is the double regressor's (the same operations), so its sign picks the vertex as the values do:
  // with C_i = Y_i. pi_c and R_i = sum sign(Y_ik) Y_ik delta_k, the worst value is C_i + sign(C_i) R_i and
  // its derivative, the vertex's RNEA derivative, is dC_i + sign(C_i) dR_i.
  constexpr int kDirections = 3 * kMaxJoints;
  using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, kDirections, 1>>;
  const auto variable = [](double value, int direction) {
    Eigen::Matrix<double, kDirections, 1> d = Eigen::Matrix<double, kDirections, 1>::Zero();
    d[direction] = 1.0;
    return Scalar(value, d);
  };
  std::array<M3<Scalar>, kMaxJoints> Rs;
  std::array<Scalar, kMaxJoints> qds, qdds, centre, radius;
  fill_unused_joints(n, Rs, qds, qdds);
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    Rs[i] = b.origin_rotation.cast<Scalar>() * axis_rotation(b.axis, variable(q[i], i));
    qds[i] = variable(qd[i], kMaxJoints + i);
    qdds[i] = variable(qdd[i], 2 * kMaxJoints + i);
    centre[i] = radius[i] = Scalar(0.0, Eigen::Matrix<double, kDirections, 1>::Zero());
  }
  visit_regressor<Scalar>(model, Rs.data(), qds.data(), qdds.data(), [&](int i, int b, const Scalar* y) {
    const InertialParameters& c = set.centre[b];
    const InertialParameters& w = set.half_width[b];
    for (int k = 0; k < kP; ++k) {
      centre[i] += y[k] * c[k];
      if (w[k] != 0.0) radius[i] += y[k] * (sign_or_plus(y[k].value()) * w[k]);
    }
  });
  dq.resize(n, n);
  dqd.resize(n, n);
  dqdd.resize(n, n);
  for (int i = 0; i < n; ++i) {
    centre[i] += drive_torque(model.bodies[i], qds[i], qdds[i]);
    const double s = sign_or_plus(centre[i].value());
    tau[i] = centre[i].value() + s * radius[i].value();
    const Eigen::Matrix<double, kDirections, 1> d = centre[i].derivatives() + s * radius[i].derivatives();
    for (int j = 0; j < n; ++j) {
      dq(i, j) = d[j];
      dqd(i, j) = d[kMaxJoints + j];
      dqdd(i, j) = d[2 * kMaxJoints + j];
    }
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
  fill_unused_joints(n, Rs, qds, qdds);
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    Rs[i] = b.origin_rotation.cast<Scalar>() * axis_rotation(b.axis, along(q[i], qd[i]));
    qds[i] = along(qd[i], qdd[i]);
    qdds[i] = along(qdd[i], qddd[i]);
  }
  Rows dY, vertex;
  for (int i = 0; i < n; ++i) dY[i].fill(0.0);
  visit_regressor<Scalar>(model, Rs.data(), qds.data(), qdds.data(),
                          [&](int i, int b, const Scalar* y) {
                            for (int k = 0; k < kP; ++k) dY[i][kP * b + k] = y[k].derivatives()[0];
                          });
  std::array<double, kMaxJoints> drive_rate{};
  for (int i = 0; i < n; ++i) drive_rate[i] = drive_torque(model.bodies[i], qdd[i], qddd[i]);
  worst_vertices(model, set, dY, drive_rate.data(), mass ? &vertex : nullptr, rate);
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
      (*mass)(i, j) = m + (i == j ? model.bodies[i].drive.armature_kgm2 : 0.0);
    }
  }
}

}  // namespace knotspan
