#pragma once
// A joint-space trajectory q(t) = sum_k c_k B_k(t / T), and the boundary control points that pin q, qd, qdd
// at both ends.
#include <Eigen/Core>

#include "planner/request/boundary_state.hpp"
#include "planner/spline/bspline_basis.hpp"
#include "planner/spline/joint_trajectory.hpp"

namespace knotspan {

// The longest trajectory knotspan plans, reads or replays (docs/cli.md, "Bounds"): a file's duration_s, a CSV's
// time span, SolverOptions::max_duration_s. An arm's motion takes seconds (the planner's own upper bound on
// T is 120 s); what bounds a longer one is its replay: physics steps (sim/executor.hpp), CSV rows and video
// frames all grow with it, and 300 s at the default 1 kHz is 300,500 steps.
inline constexpr double kMaxTrajectoryDuration_s = 300.0;

// final: calls on a SplineTrajectory itself (the planner's hot loops) are not virtual.
struct SplineTrajectory final : JointTrajectory {
  BSplineBasis basis{5, 16};
  double duration = 1.0;    // T, seconds
  Eigen::MatrixXd control;  // num_control x dof

  int dof() const override { return static_cast<int>(control.cols()); }
  double duration_s() const override { return duration; }
  // State at time t in [0, T] (clamped). Any output may be null.
  void evaluate(double t, double* q, double* qd, double* qdd) const override;
  // The basis parameter evaluate(t) uses.
  double u_at(double t) const;
  // evaluate(t) from the basis at u_at(t), given (first non-zero control point, values, u-derivatives), as
  // BSplineBasis::evaluate returns them: bit for bit evaluate's state (a caller with the basis tabled at
  // fixed u saves its evaluation). Any output may be null.
  void evaluate_basis(int first, const double* b0, const double* b1, const double* b2, double* q, double* qd,
                      double* qdd) const;
  // Jerk (the third time derivative) at t, and from the basis's third u-derivative b3 at u_at(t) as
  // BSplineBasis::evaluate returns it (bit for bit the same).
  void evaluate_jerk(double t, double* qddd) const;
  void evaluate_jerk_basis(int first, const double* b3, double* qddd) const;
};

// The first three and last three control points of every joint, as functions of T: rows 0..2 are c_0..c_2,
// rows 3..5 are c_{K-3}..c_{K-1}. Their T-derivatives are non-zero when a boundary velocity or
// acceleration is non-zero (q'(u) = T qd(t), q''(u) = T^2 qdd(t)).
struct BoundaryControl {
  Eigen::MatrixXd value;  // 6 x dof
  Eigen::MatrixXd d_dT;   // 6 x dof
};
BoundaryControl boundary_control(const BSplineBasis& basis, const BoundaryState& start,
                                 const BoundaryState& goal, double T);

}  // namespace knotspan
