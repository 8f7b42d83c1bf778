#pragma once
// The bounds every constraint row is normalised against (eq. 6 of the paper), and their names.
#include <array>

#include "planner/robot/robot_model.hpp"

namespace knotspan {

struct LimitSet {
  JointVector q_lower, q_upper, qd_max, qdd_max, tau_max;
  double tcp_max = 0.0;
  double self_min_m = 0.0;                          // required self clearance
  std::array<double, kMaxShapes> external_min_m{};  // required clearance per external shape
};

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

enum class RowFamily { kPosition, kVelocity, kAcceleration, kTorque, kTcpSpeed, kSelfCollision, kCollision };
RowFamily row_family(const RowLayout& layout, int row);
const char* family_name(RowFamily f);

}  // namespace knotspan
