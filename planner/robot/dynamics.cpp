#include "planner/robot/dynamics.hpp"

#include <array>

#include "planner/robot/kinematics.hpp"

namespace knotspan {

namespace {

// R[i]: parent body -> body i rotation at the configuration.
void rnea_core(const RobotModel& model, const Eigen::Matrix3d* R, const double* qd, const double* qdd,
               double* tau) {
  const int n = model.dof();
  std::array<Eigen::Vector3d, kMaxJoints> w, dw, a, f, m;
  // Gravity enters as an upward acceleration of the base, expressed in the base frame.
  Eigen::Vector3d w_prev = Eigen::Vector3d::Zero(), dw_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_prev = -(model.base_pose.linear().transpose() * model.gravity);
  for (int i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    const Eigen::Matrix3d Rt = R[i].transpose();
    const Eigen::Vector3d& r = b.origin_translation;  // body origin in the parent frame
    const Eigen::Vector3d w_in = Rt * w_prev;
    w[i] = w_in + b.axis * qd[i];
    dw[i] = Rt * dw_prev + b.axis * qdd[i] + w_in.cross(b.axis * qd[i]);
    a[i] = Rt * (a_prev + dw_prev.cross(r) + w_prev.cross(w_prev.cross(r)));
    const Eigen::Vector3d ac = a[i] + dw[i].cross(b.com) + w[i].cross(w[i].cross(b.com));
    f[i] = b.mass * ac;
    m[i] = b.inertia_com * dw[i] + w[i].cross(b.inertia_com * w[i]);
    w_prev = w[i];
    dw_prev = dw[i];
    a_prev = a[i];
  }
  Eigen::Vector3d f_child = Eigen::Vector3d::Zero(), n_child = Eigen::Vector3d::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Body& b = model.bodies[i];
    Eigen::Vector3d fi = f[i], ni = m[i] + b.com.cross(f[i]);
    if (i + 1 < n) {
      const Eigen::Vector3d fc = R[i + 1] * f_child;
      fi += fc;
      ni += R[i + 1] * n_child + model.bodies[i + 1].origin_translation.cross(fc);
    }
    tau[i] = b.axis.dot(ni);
    if (b.drive.any()) tau[i] += b.drive.armature_kgm2 * qdd[i] + b.drive.viscous_nms * qd[i];
    f_child = fi;
    n_child = ni;
  }
}

}  // namespace

void rnea(const RobotModel& model, const double* q, const double* qd, const double* qdd, double* tau) {
  std::array<Eigen::Matrix3d, kMaxJoints> R;
  for (int i = 0; i < model.dof(); ++i)
    R[i] = model.bodies[i].origin_rotation * axis_rotation(model.bodies[i].axis, q[i]);
  rnea_core(model, R.data(), qd, qdd, tau);
}

void rnea(const RobotModel& model, const FrameState& fs, const double* qd, const double* qdd, double* tau) {
  rnea_core(model, fs.R_parent.data(), qd, qdd, tau);
}

void gravity_torques(const RobotModel& model, const double* q, double* tau) {
  std::array<double, kMaxJoints> zero{};
  rnea(model, q, zero.data(), zero.data(), tau);
}

}  // namespace knotspan
