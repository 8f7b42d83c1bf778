#pragma once
// Where each constraint row sits within one sample's rows, and which family it belongs to.
#include "planner/robot/robot_model.hpp"

namespace knotspan {

// Row layout within one sample: [q (n) | qd (n) | qdd (n) | tau (n) | tcp | self | external (n_ext)].
struct RowLayout {
  int dof = 0, n_external = 0;
  int q(int j) const { return j; }
  int qd(int j) const { return dof + j; }
  int qdd(int j) const { return 2 * dof + j; }
  int tau(int j) const { return 3 * dof + j; }
  int tcp() const { return 4 * dof; }
  int self() const { return 4 * dof + 1; }
  int external(int e) const { return 4 * dof + 2 + e; }
  int rows() const { return 4 * dof + 2 + n_external; }
  bool is_collision(int r) const { return r >= self(); }
};

// rows() of the largest robot: fixed-size per-sample storage.
constexpr int kMaxRowsPerSample = 4 * kMaxJoints + 2 + kMaxShapes;

enum class RowFamily { kPosition, kVelocity, kAcceleration, kTorque, kTcpSpeed, kSelfCollision, kCollision };
RowFamily row_family(const RowLayout& layout, int row);
const char* family_name(RowFamily f);
// Families whose rows change with the duration T for a fixed path (speeds ~ 1/T, accelerations ~ 1/T^2,
// torques through them): a time-optimal plan has one of these binding (solve/time_optimality).
inline bool depends_on_duration(RowFamily f) {
  return f == RowFamily::kVelocity || f == RowFamily::kAcceleration || f == RowFamily::kTorque ||
         f == RowFamily::kTcpSpeed;
}
// Which member of its family a row is: the joint of a joint row, the external shape (index into
// RobotModel::external_shapes) of a clearance row, -1 for the single TCP-speed and self-collision rows.
int family_member(const RowLayout& layout, int row);

}  // namespace knotspan
