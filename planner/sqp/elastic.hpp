#pragma once
// Elastic mode: when the linearisation g + J d <= 0 has no solution inside the bounds, the SQP solves
//   min ½dᵀBd + cᵀd + ρξ + ½ρξ²  s.t.  g_i + J_i d <= ξ max(0, g_i),  0 <= ξ <= 1,  bounds on d,
// which is always feasible (d = 0, ξ = 1) and asks for the largest share 1 − ξ of the violation the
// linearisation can remove. Why one slack and not one per row: one more variable keeps the QP at
// n + 1 = 62 columns (per-row slacks would add ~300 and make every QP five times larger), and in knotspan an
// infeasible linearisation comes from a few clearance rows whose linear models disagree, not from a single
// hopeless row (the same relaxation as Powell's/Schittkowski's SQP codes, here with a large penalty ρ).
#include "planner/sqp/qp.hpp"

namespace knotspan::sqp {

struct ElasticResult {
  QpResult qp;      // d and multipliers of the original rows/bounds (ξ removed)
  double xi = 1.0;  // share of the violation the step leaves
};

ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho,
                            const QpOptions& options = {});

}  // namespace knotspan::sqp
