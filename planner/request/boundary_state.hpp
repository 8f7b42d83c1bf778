#pragma once
// The state a motion starts or ends in: joint positions, velocities and accelerations (the clamped spline's
// first and last three control points follow from it and the duration).
#include <string>

#include "planner/robot/robot_model.hpp"

namespace knotspan {

struct BoundaryState {
  JointVector q, qd, qdd;
  static BoundaryState at_rest(const JointVector& q);
};

/// Checks a state against the robot's limits; throws InputError naming `what` (e.g. "--start") and the joint.
void check_state(const RobotModel& robot, const BoundaryState& s, const std::string& file,
                 const std::string& what);

}  // namespace knotspan
