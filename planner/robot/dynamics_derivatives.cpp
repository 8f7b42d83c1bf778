#include "planner/robot/dynamics_derivatives.hpp"

#include <array>
#include <unsupported/Eigen/AutoDiff>

#include "planner/geometry/axis_rotation.hpp"

namespace knotspan {

namespace {

// One derivative direction per q_j, qd_j, qdd_j; fixed size so that nothing is allocated.
constexpr int kDirections = 3 * kMaxJoints;
using Derivatives = Eigen::Matrix<double, kDirections, 1>;
using Scalar = Eigen::AutoDiffScalar<Derivatives>;
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;

Vec3 lift(const Eigen::Vector3d& v) {
  return v.cast<Scalar>();
}

Scalar variable(double value, int direction) {
  Derivatives d = Derivatives::Zero();
  d[direction] = 1.0;
  return Scalar(value, d);
}

}  // namespace

void rnea_derivatives(const RobotModel& model, const double* q, const double* qd, const double* qdd,
                      double* tau, JointMatrix& dq, JointMatrix& dqd, JointMatrix& dqdd) {
  const int n = model.dof();
  std::array<Mat3, kMaxJoints> R;
  std::array<Vec3, kMaxJoints> f, m;
  Vec3 w_prev = Vec3::Zero(), dw_prev = Vec3::Zero();
  Vec3 a_prev = lift(-(model.base_pose.linear().transpose() * model.gravity));
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    const Scalar qi = variable(q[i], i), qdi = variable(qd[i], kMaxJoints + i),
                 qddi = variable(qdd[i], 2 * kMaxJoints + i);
    R[i] = b.origin_rotation.cast<Scalar>() * axis_rotation(b.axis, qi);
    const Mat3 Rt = R[i].transpose();
    const Vec3 r = lift(b.origin_translation), axis = lift(b.axis), com = lift(b.com);
    const Vec3 w_in = Rt * w_prev;
    const Vec3 w = w_in + axis * qdi;
    const Vec3 dw = Rt * dw_prev + axis * qddi + w_in.cross(axis * qdi);
    const Vec3 a = Rt * (a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r)));
    const Vec3 ac = a + dw.cross(com) + w.cross(w.cross(com));
    const Mat3 I = b.inertia_com.cast<Scalar>();
    f[i] = ac * Scalar(b.mass);
    m[i] = I * dw + w.cross(I * w);
    w_prev = w;
    dw_prev = dw;
    a_prev = a;
  }
  dq.resize(n, n);
  dqd.resize(n, n);
  dqdd.resize(n, n);
  Vec3 f_child = Vec3::Zero(), n_child = Vec3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Body& b = model.bodies[i];
    Vec3 fi = f[i], ni = m[i] + lift(b.com).cross(f[i]);
    if (i + 1 < n) {
      const Vec3 fc = R[i + 1] * f_child;
      fi += fc;
      ni += R[i + 1] * n_child + lift(model.bodies[i + 1].origin_translation).cross(fc);
    }
    const Scalar t = lift(b.axis).dot(ni);
    tau[i] = t.value();
    for (int j = 0; j < n; ++j) {
      dq(i, j) = t.derivatives()[j];
      dqd(i, j) = t.derivatives()[kMaxJoints + j];
      dqdd(i, j) = t.derivatives()[2 * kMaxJoints + j];
    }
    if (b.drive.any()) {
      tau[i] += b.drive.armature_kgm2 * qdd[i] + b.drive.viscous_nms * qd[i];
      dqd(i, i) += b.drive.viscous_nms;
      dqdd(i, i) += b.drive.armature_kgm2;
    }
    f_child = fi;
    n_child = ni;
  }
}

}  // namespace knotspan
