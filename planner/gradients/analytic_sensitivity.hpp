#pragma once
// The `analytic` strategy's rows: no finite differences, except the torque-rate rows' derivatives in
// (q, qd, qdd), central differences of the exact torque rate (there are no second derivatives of RNEA).
//   torque:     exact d tau / d(q, qd, qdd) by forward-mode differentiation of RNEA
//   (dynamics_derivatives.hpp); TCP speed:  v = J(q) qd, so d|v|/d qd = v^T J / |v| and d|v|/d q_k = v^T
//   dJ/dq_k qd / |v| with
//               dJ_i/dq_k = z_k x J_i (k <= i), z_i x J_k (k > i) for the geometric Jacobian;
//   distances:  d d/d q = n^T (J_a(p_a) - J_b(p_b)): the witness normal times the point Jacobians of the two
//               witness points (envelope theorem; the point on a static obstacle has no Jacobian).
#include "planner/gradients/hybrid_sensitivity.hpp"

namespace knotspan {

void analytic_sensitivity(const TrajectoryProblem& problem, const LimitSet& limits, const SampleState& s,
                          const SampleValues& v, const Families& need, RowSensitivity& out);

}  // namespace knotspan
