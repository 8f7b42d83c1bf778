#pragma once
// Exact derivatives of inverse dynamics: d tau / d(q, qd, qdd), by forward-mode automatic differentiation of
// the same recursive Newton-Euler algorithm (no finite differences).
#include <Eigen/Core>

#include "planner/robot/robot_model.hpp"

namespace knotspan {

using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;

// tau and its Jacobians (row i: joint torque i, column j: joint variable j).
void rnea_derivatives(const RobotModel& model, const double* q, const double* qd, const double* qdd,
                      double* tau, JointMatrix& dtau_dq, JointMatrix& dtau_dqd, JointMatrix& dtau_dqdd);

}  // namespace knotspan
