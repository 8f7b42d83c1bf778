#include "planner/problem/row_layout.hpp"

namespace knotspan {

RowFamily row_family(const RowLayout& l, int r) {
  if (r < l.dof) return RowFamily::kPosition;
  if (r < 2 * l.dof) return RowFamily::kVelocity;
  if (r < 3 * l.dof) return RowFamily::kAcceleration;
  if (r < l.tau(0)) return RowFamily::kJerk;
  if (r < l.tau(0) + l.dof) return RowFamily::kTorque;
  if (r < l.tcp()) return RowFamily::kTorqueRate;
  if (r == l.tcp()) return RowFamily::kTcpSpeed;
  if (r == l.self()) return RowFamily::kSelfCollision;
  return RowFamily::kCollision;
}

const char* family_name(RowFamily f) {
  switch (f) {
    case RowFamily::kPosition:
      return "position";
    case RowFamily::kVelocity:
      return "velocity";
    case RowFamily::kAcceleration:
      return "acceleration";
    case RowFamily::kJerk:
      return "jerk";
    case RowFamily::kTorque:
      return "torque";
    case RowFamily::kTorqueRate:
      return "torque_rate";
    case RowFamily::kTcpSpeed:
      return "tcp_speed";
    case RowFamily::kSelfCollision:
      return "self_collision";
    case RowFamily::kCollision:
      return "collision";
  }
  return "?";
}

int family_member(const RowLayout& l, int r) {
  if (r < l.tcp()) return r % l.dof;
  if (r > l.self()) return r - l.external(0);
  return -1;
}

}  // namespace knotspan
