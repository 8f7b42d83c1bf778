#pragma once
// Where each constraint row sits within one sample's rows, and which family it belongs to.
#include "planner/robot/robot_model.hpp"

namespace knotspan {

// Row layout within one sample: [q (n) | qd (n) | qdd (n) | jerk (n_jerk) | tau (n) |
// torque rate (n_torque_rate) | tcp | self | external (n_ext)]. n_jerk (n_torque_rate) is dof for a robot
// with jerk (torque-rate) limits and 0 without: a robot without them has exactly the rows (and so the plans)
// it had before those rows existed.
struct RowLayout {
  int dof = 0, n_external = 0, n_jerk = 0, n_torque_rate = 0;
  int q(int j) const { return j; }
  int qd(int j) const { return dof + j; }
  int qdd(int j) const { return 2 * dof + j; }
  int jerk(int j) const { return 3 * dof + j; }  // only when has_jerk()
  int tau(int j) const { return 3 * dof + n_jerk + j; }
  int torque_rate(int j) const { return 4 * dof + n_jerk + j; }  // only when has_torque_rate()
  int tcp() const { return 4 * dof + n_jerk + n_torque_rate; }
  int self() const { return tcp() + 1; }
  int external(int e) const { return tcp() + 2 + e; }
  int rows() const { return tcp() + 2 + n_external; }
  bool has_jerk() const { return n_jerk > 0; }
  bool has_torque_rate() const { return n_torque_rate > 0; }
  // Samples need the jerk: for the jerk rows, and for the torque rate (M jerk).
  bool needs_jerk() const { return has_jerk() || has_torque_rate(); }
  bool is_collision(int r) const { return r >= self(); }
  // Rows that depend on one joint's spline only (q, qd, qdd, jerk): the decoupled blocks of eq. (9).
  bool is_joint_local(int r) const { return r < tau(0); }
};

// rows() of the largest robot: fixed-size per-sample storage.
constexpr int kMaxRowsPerSample = 6 * kMaxJoints + 2 + kMaxShapes;

// kCollision stays last (tables indexed by family are sized by it).
enum class RowFamily {
  kPosition,
  kVelocity,
  kAcceleration,
  kJerk,
  kTorque,
  kTorqueRate,
  kTcpSpeed,
  kSelfCollision,
  kCollision
};
RowFamily row_family(const RowLayout& layout, int row);
const char* family_name(RowFamily f);
// Families whose rows change with the duration T for a fixed path (speeds ~ 1/T, accelerations ~ 1/T^2,
// jerks ~ 1/T^3, torques through them): a time-optimal plan has one of these binding (solve/time_optimality).
inline bool depends_on_duration(RowFamily f) {
  return f == RowFamily::kVelocity || f == RowFamily::kAcceleration || f == RowFamily::kJerk ||
         f == RowFamily::kTorque || f == RowFamily::kTorqueRate || f == RowFamily::kTcpSpeed;
}
// Which member of its family a row is: the joint of a joint row, the external shape (index into
// RobotModel::external_shapes) of a clearance row, -1 for the single TCP-speed and self-collision rows.
int family_member(const RowLayout& layout, int row);

}  // namespace knotspan
