#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm, in body frames, with gravity.
#include "planner/robot/robot_model.hpp"

namespace knotspan {

/// tau = M(q) qdd + C(q, qd) qd + g(q), plus each joint's drive (armature qdd + viscous qd; JointDrive in
/// robot_model.hpp). All arrays have model.dof() entries. Allocation-free.
void rnea(const RobotModel& model, const double* q, const double* qd, const double* qdd, double* tau);

struct FrameState;
/// The same from the rotations forward_kinematics already computed at q (no trigonometry).
void rnea(const RobotModel& model, const FrameState& fk_at_q, const double* qd, const double* qdd,
          double* tau);

/// Gravity torques g(q) (qd = qdd = 0).
void gravity_torques(const RobotModel& model, const double* q, double* tau);

}  // namespace knotspan
