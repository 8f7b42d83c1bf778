#pragma once
// The worst joint torques over a RobustSet (robust_set.hpp), exact in closed form. tau = Y(q, qd, qdd) pi is
// linear in the inertial parameters (no constant term: gravity enters as a base acceleration), so over the box
// pi_c +- delta the largest |tau_i| is |tau_i(pi_c)| + r_i with r_i = sum_k |Y_ik| delta_k, attained at the
// vertex pi_c + sign(tau_i(pi_c)) sign(Y_i.) delta. The signed value tau_i(pi_c) + sign(tau_i(pi_c)) r_i is
// what the torque rows take for tau_i (|.| of it is the bound), and since it is RNEA at a vertex that does not
// change while no sign does, its derivatives are that vertex's RNEA derivatives (the same piecewise
// smoothness as |tau| in the nominal rows). A joint's drive (armature qdd + viscous qd, robot_model.hpp) is
// the same on every plant of the box: it moves the centre, tau_i(pi_c) + drive_i, and the rule holds around it.
#include <Eigen/Core>

#include "planner/robot/dynamics_derivatives.hpp"
#include "planner/robot/robust_set.hpp"

namespace knotspan {

/// Y (dof x 10 dof): column 10 b + k is the torque of a chain whose only nonzero parameter is body b's k-th
/// (InertialParameters' order), so that tau = Y [pi_0; ...; pi_{n-1}] plus the drives' torque.
void torque_regressor(const RobotModel& model, const double* q, const double* qd, const double* qdd,
                      Eigen::MatrixXd& Y);

/// The signed worst torques above, from the rotations forward kinematics computed (FrameState::R_parent).
void robust_torques(const RobotModel& model, const RobustSet& set, const Eigen::Matrix3d* R_parent,
                    const double* qd, const double* qdd, double* tau);
/// The same from q.
void robust_torques(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                    const double* qdd, double* tau);
/// The same with their exact derivatives (row i: joint i; column j: q_j, qd_j, qdd_j) at the vertices the
/// values chose.
void robust_torque_derivatives(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                               const double* qdd, double* tau, JointMatrix& dq, JointMatrix& dqd,
                               JointMatrix& dqdd);
/// The signed worst torque rates dtau_i/dt over the box (dtau/dt = dY/dt pi is linear in pi too): the same
/// rule with Y's time derivative along (qd, qdd, qddd). With `mass`, d(rate_i)/d(qddd_j) at the chosen
/// vertex (that plant's mass matrix row i).
void robust_torque_rates(const RobotModel& model, const RobustSet& set, const double* q, const double* qd,
                         const double* qdd, const double* qddd, double* rate, JointMatrix* mass = nullptr);

}  // namespace knotspan
