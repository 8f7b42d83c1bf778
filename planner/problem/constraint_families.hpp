#pragma once
// The one home of every constraint family's rule: its normalised row g (eq. 6; g <= 0 feasible, 0 at the
// limit, -1 for a row that can never bind) from the family's physical quantity y and its limit, and the
// derivative dg/dy (eq. 13; sign(0) = 0 as in the paper, where |.| has no derivative). constraint_rows()
// builds a sample's rows from these, and both sensitivities (hybrid and analytic) take dg/dy from here and
// only differentiate y. Inline: they sit in the innermost loops of every evaluation and Jacobian.
#include <cmath>

#include "planner/problem/limits.hpp"
#include "planner/util/sign.hpp"

namespace knotspan::family {

// Joint position: eq. (6) over [lower, upper], 2 |q - m| / r - 1 with m the midpoint and r the range. A joint
// without finite limits (continuous) never binds.
inline double position_row(const LimitSet& l, int j, double q) {
  if (!std::isfinite(l.q_lower[j]) || !std::isfinite(l.q_upper[j])) return -1.0;
  return 2.0 * std::abs(q - 0.5 * (l.q_lower[j] + l.q_upper[j])) / (l.q_upper[j] - l.q_lower[j]) - 1.0;
}
inline double position_derivative(const LimitSet& l, int j, double q) {
  if (!std::isfinite(l.q_lower[j]) || !std::isfinite(l.q_upper[j])) return 0.0;
  return 2.0 * sign(q - 0.5 * (l.q_lower[j] + l.q_upper[j])) / (l.q_upper[j] - l.q_lower[j]);
}

// Joint velocity, acceleration, jerk and torque: eq. (6) over the symmetric range [-max, max], |y| / max - 1.
inline double velocity_row(const LimitSet& l, int j, double qd) {
  return std::abs(qd) / l.qd_max[j] - 1.0;
}
inline double velocity_derivative(const LimitSet& l, int j, double qd) {
  return sign(qd) / l.qd_max[j];
}
inline double acceleration_row(const LimitSet& l, int j, double qdd) {
  return std::abs(qdd) / l.qdd_max[j] - 1.0;
}
inline double acceleration_derivative(const LimitSet& l, int j, double qdd) {
  return sign(qdd) / l.qdd_max[j];
}
// Jerk (the spline's third derivative, linear in the control points times T^-3): only for a robot with jerk
// limits (LimitSet::jerk_max not empty).
inline double jerk_row(const LimitSet& l, int j, double qddd) {
  return std::abs(qddd) / l.jerk_max[j] - 1.0;
}
inline double jerk_derivative(const LimitSet& l, int j, double qddd) {
  return sign(qddd) / l.jerk_max[j];
}
// Torque rate dtau/dt = dtau/dq qd + dtau/dqd qdd + M jerk (RNEA's derivatives along the motion): only for
// a robot with torque-rate limits (LimitSet::tau_rate_max not empty).
inline double torque_rate_row(const LimitSet& l, int j, double tau_rate) {
  return std::abs(tau_rate) / l.tau_rate_max[j] - 1.0;
}
inline double torque_rate_derivative(const LimitSet& l, int j, double tau_rate) {
  return sign(tau_rate) / l.tau_rate_max[j];
}
inline double torque_row(const LimitSet& l, int j, double tau) {
  return std::abs(tau) / l.tau_max[j] - 1.0;
}
inline double torque_derivative(const LimitSet& l, int j, double tau) {
  return sign(tau) / l.tau_max[j];
}

// TCP speed (>= 0): eq. (6) over [-v_max, v_max] rather than the paper's [0, v_max]: identical at the upper
// bound, but a standstill (the ends of every trajectory) is not reported as an active row with a meaningless
// gradient.
inline double tcp_speed_row(const LimitSet& l, double speed) {
  return speed / l.tcp_max - 1.0;
}
inline double tcp_speed_derivative(const LimitSet& l) {
  return 1.0 / l.tcp_max;
}

// Clearance (self collision: the worst enabled pair; external: a shape's nearest obstacle), in metres: the
// required clearance minus the distance. A row with nothing to measure (no self pairs, no obstacle) never
// binds.
inline double clearance_row(double required_m, double distance_m, bool measured) {
  return measured ? required_m - distance_m : -1.0;
}
constexpr double kClearanceDerivative = -1.0;  // dg/d(distance)

}  // namespace knotspan::family
