#pragma once
// Forward kinematics and the geometric point Jacobian over fixed-size storage (no heap in the hot path).
#include <Eigen/Core>
#include <array>

#include "planner/geometry/axis_rotation.hpp"
#include "planner/robot/robot_model.hpp"

namespace knotspan {

/// World poses of the base frame and of every body frame at one configuration.
struct FrameState {
  int dof = 0;
  Eigen::Matrix3d base_R;
  Eigen::Vector3d base_p;
  std::array<Eigen::Matrix3d, kMaxJoints> R;  ///< body frame orientation in the world
  std::array<Eigen::Vector3d, kMaxJoints> p;  ///< body frame origin in the world
  std::array<Eigen::Vector3d, kMaxJoints> axis_world;
  std::array<Eigen::Matrix3d, kMaxJoints> R_parent;  ///< parent body frame -> body frame (reused by RNEA)

  const Eigen::Matrix3d& rotation(int body) const { return body < 0 ? base_R : R[body]; }
  const Eigen::Vector3d& origin(int body) const { return body < 0 ? base_p : p[body]; }
  Eigen::Vector3d point(int body, const Eigen::Vector3d& local) const {
    return rotation(body) * local + origin(body);
  }
};

using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;

/// Every body's frame (world <- body) at q, into `out`.
void forward_kinematics(const RobotModel& model, const double* q, FrameState& out);
/// The same when only q[moved] differs from the q `out` holds: the frames before `moved` and the joint
/// rotations of the later bodies (R_parent) are kept, so only one sine/cosine is taken (a finite difference in
/// one joint, gradients/hybrid). Bit for bit what forward_kinematics gives at q.
void forward_kinematics_joint_moved(const RobotModel& model, const double* q, int moved, FrameState& out);

/// A link's frame in the world (its body's frame times the link's fixed offset in it).
Eigen::Isometry3d link_pose(const RobotModel& model, const FrameState& fs, int link);

/// Linear-velocity Jacobian of a world point rigidly attached to `body`.
void point_jacobian(const RobotModel& model, const FrameState& fs, int body,
                    const Eigen::Vector3d& point_world, PointJacobian& J);

/// The TCP point in the world.
Eigen::Vector3d tcp_position(const RobotModel& model, const FrameState& fs);
/// TCP velocity J(q) qd.
Eigen::Vector3d tcp_velocity(const RobotModel& model, const FrameState& fs, const double* qd);

}  // namespace knotspan
