#include "planner/robot/kinematics.hpp"

#include <cmath>

namespace knotspan {

namespace {

// Poses of bodies first..dof-1 from their R_parent (already set) and the frames before `first`.
void chain_from(const RobotModel& model, int first, FrameState& out) {
  const Eigen::Matrix3d* Rp = first > 0 ? &out.R[first - 1] : &out.base_R;
  const Eigen::Vector3d* pp = first > 0 ? &out.p[first - 1] : &out.base_p;
  for (int i = first; i < out.dof; ++i) {
    const Body& b = model.bodies[i];
    out.p[i] = (*Rp) * b.origin_translation + *pp;
    out.R[i] = (*Rp) * out.R_parent[i];
    out.axis_world[i] = out.R[i] * b.axis;  // the joint rotation leaves its own axis fixed
    Rp = &out.R[i];
    pp = &out.p[i];
  }
}

void set_joint_rotation(const RobotModel& model, const double* q, int i, FrameState& out) {
  const Body& b = model.bodies[i];
  out.R_parent[i] = b.origin_rotation * axis_rotation(b.axis, q[i]);
}

}  // namespace

void forward_kinematics(const RobotModel& model, const double* q, FrameState& out) {
  out.dof = model.dof();
  out.base_R = model.base_pose.linear();
  out.base_p = model.base_pose.translation();
  for (int i = 0; i < out.dof; ++i) set_joint_rotation(model, q, i, out);
  chain_from(model, 0, out);
}

void forward_kinematics_joint_moved(const RobotModel& model, const double* q, int moved, FrameState& out) {
  set_joint_rotation(model, q, moved, out);
  chain_from(model, moved, out);
}

Eigen::Isometry3d link_pose(const RobotModel& model, const FrameState& fs, int link) {
  const LinkFrame& lf = model.links[link];
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.linear() = fs.rotation(lf.body);
  body.translation() = fs.origin(lf.body);
  return body * lf.in_body;
}

void point_jacobian(const RobotModel& model, const FrameState& fs, int body, const Eigen::Vector3d& x,
                    PointJacobian& J) {
  J.setZero(3, model.dof());
  for (int i = 0; i <= body; ++i) J.col(i) = fs.axis_world[i].cross(x - fs.p[i]);
}

Eigen::Vector3d tcp_position(const RobotModel& model, const FrameState& fs) {
  return fs.point(model.tcp_body, model.tcp_in_body);
}

Eigen::Vector3d tcp_velocity(const RobotModel& model, const FrameState& fs, const double* qd) {
  const Eigen::Vector3d x = tcp_position(model, fs);
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  for (int i = 0; i <= model.tcp_body; ++i) v += fs.axis_world[i].cross(x - fs.p[i]) * qd[i];
  return v;
}

}  // namespace knotspan
