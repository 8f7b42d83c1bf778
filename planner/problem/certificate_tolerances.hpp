#pragma once
// The tolerances of a plan's KKT certificate (planner/solve/kkt_certificate.hpp), in one place.
//
// Why these values:
// - A row is active, and its violation acceptable, within the project's acceptance tolerance on a row: 5e-3
//   of a normalised limit, 5e-4 m of a clearance. The verdict judges the true limits to rounding; the solver
//   limits the certificate reads are tighter than those by design, so a plan that passed the verdict sits
//   within these of the solver's limits or inside them. A row farther inside cannot bind within that
//   tolerance and gets no multiplier.
// - Stationarity and complementarity are held to 1e-4: the optimality tolerance the sqp's own stopping test
//   states for itself (planner/sqp/convergence.hpp), so OPTIMAL certifies what a CONVERGED solve claims,
//   at the precision it claims it, without the loose decrease path.
//   Stationarity is ||grad T + sum lambda_i grad g_i + bound terms||_2 / ||grad T||_2 with the best
//   non-negative lambda (least squares); complementarity is sum lambda_i |g_i| / T: the duration the
//   slack of the rows given multipliers could still buy, as a share of T.
// - A variable sits on its box bound within 1e-9 (relative, 1 as the least scale): the bounds are set
//   exactly by the solvers, so only rounding separates an iterate from them.
namespace knotspan {

struct CertificateTolerances {
  double normalised_row = 5e-3;  // active window and allowed violation of a normalised row
  double clearance_m = 5e-4;     // the same for a clearance row
  double stationarity = 1e-4;    // relative to ||grad T||
  double complementarity = 1e-4;  // relative to T
  double bound_activity = 1e-9;  // relative distance to a box bound that counts as on it
};

inline constexpr CertificateTolerances kCertificateTolerances{};

}  // namespace knotspan
