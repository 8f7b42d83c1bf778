#pragma once
// The hybrid chain rule of spdup2/spdup3 (eqs. 13-28): at one sample, dg/dq, dg/dqd, dg/dqdd for every row
// (closed form for the kinematic rows, forward differences w.r.t. each joint's q, qd, qdd for the coupled
// rows), then mapped to z through the precomputed basis values.
#include <Eigen/Core>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/sqp/sparse_rows.hpp"

namespace knotspan {

struct RowSensitivity {
  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRowsPerSample, kMaxJoints>;
  Mat dq, dqd, dqdd;  // rows_per_sample x dof
  // d(row)/d(jerk): only the jerk rows depend on it, one joint each (their closed form, sign / max), so a
  // vector over joints rather than another matrix; unused without jerk rows.
  std::array<double, kMaxJoints> djerk{};
  // d(torque-rate row)/d(jerk of each joint): M / tau_rate_max; set only with torque-rate rows.
  Mat dqddd;
  // d(q, qd, qdd, jerk)/dT at the sample (from qd = q'/T, qdd = q''/T^2, jerk = q'''/T^3 and the
  // T-dependent boundary control points).
  std::array<double, kMaxJoints> dq_dT{}, dqd_dT{}, dqdd_dT{}, djerk_dT{};
};

// Zeroes `out` and fills the decoupled rows (q, qd, qdd, jerk) in closed form (eqs. 14-16, and their third
// derivative's analogue d g / d c_k = sign(jerk) / jerk_max B'''_k / T^3).
void kinematic_sensitivity(const TrajectoryProblem& problem, const LimitSet& limits, const SampleState& s,
                           RowSensitivity& out);

// Fills the rows of one sample; `need` selects the coupled families to differentiate.
using SensitivityFn = void (*)(const TrajectoryProblem&, const LimitSet&, const SampleState&,
                               const SampleValues&, const Families&, RowSensitivity&);

// The torque-rate rows (need.torque_rate): d/d jerk exactly (the mass matrix), d/d(q, qd, qdd) by
// differences of the torque rate (the project has no second derivatives of RNEA): forward differences with
// the hybrid rule's steps, or central ones (`central`, for `analytic`: truncation ~1e-10 of the row scale).
void torque_rate_sensitivity(const TrajectoryProblem& problem, const LimitSet& limits, const SampleState& s,
                             const SampleValues& v, bool central, RowSensitivity& out);

// `need` selects the coupled families to differentiate; kinematic rows are always filled.
void hybrid_sensitivity(const TrajectoryProblem& problem, const LimitSet& limits, const SampleState& s,
                        const SampleValues& v, const Families& need, RowSensitivity& out);

// d state / dT at a sample, stored into out.dq_dT etc.
void state_time_derivative(const TrajectoryProblem& problem, const SampleBasis& b, const SampleState& s,
                           const Eigen::MatrixXd& dC_dT, double T, RowSensitivity& out);

// Writes row `r` of the sample's Jacobian into jac_row (length N_z); entries outside the support stay
// untouched.
void chain_row_to_z(const TrajectoryProblem& problem, const SampleBasis& b, double T,
                    const RowSensitivity& sens, int r, double* jac_row);
// The same row appended to J (its support in ascending columns, zeros dropped).
void chain_row_to_z(const TrajectoryProblem& problem, const SampleBasis& b, double T,
                    const RowSensitivity& sens, int r, sqp::SparseRows& J);

}  // namespace knotspan
