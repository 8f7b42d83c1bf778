#pragma once
// Elastic mode: when the linearisation g + J d <= 0 has no solution inside the bounds, the SQP solves
//   min ½dᵀBd + cᵀd + Σ_k ρ_k (ξ_k + ½ξ_k²)  s.t.  g_i + J_i d <= ξ_{k(i)} max(0, g_i),  0 <= ξ_k <= 1,
// bounds on d, which is always feasible (d = 0, every ξ = 1) and asks for the largest share of each group's
// violation the linearisation can remove; ρ_k is ρ times group k's share of the weighted violation, so the
// groups are traded as the ℓ1 merit trades them. One group is Powell's/Schittkowski's relaxation (every
// violated row shrinks by the same share 1 − ξ). Why not one slack per row: each is one more QP column
// (~300 violated rows from a random guess would make every QP five times larger); the SQP gives its own
// slack to the few most violated rows and lets the rest share one (sqp_solver.hpp's row_slacks).
#include <vector>

#include "planner/sqp/qp.hpp"

namespace knotspan::sqp {

struct ElasticResult {
  QpResult qp;      // d and multipliers of the original rows/bounds (ξ removed)
  double xi = 1.0;  // share of the violation the step leaves
};

ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho,
                            const QpOptions& options = {});
// The same with one ξ per group of rows: row i (weight[i] in the merit) relaxes by ξ_{group[i]}, each ξ
// costing ρ times its group's share of the weighted violation.
ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho, const Eigen::VectorXd& weight,
                            const std::vector<int>& group, int groups, const QpOptions& options = {});

}  // namespace knotspan::sqp
