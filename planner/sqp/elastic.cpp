#include "planner/sqp/elastic.hpp"

#include <limits>

namespace knotspan::sqp {

ElasticResult solve_elastic(const QpView& qp, const Eigen::VectorXd& g, double rho,
                            const QpOptions& options) {
  const int n = static_cast<int>(qp.c.size()), m = qp.A.rows();
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n + 1, n + 1);
  H.topLeftCorner(n, n) = qp.H;
  H(n, n) = rho;
  Eigen::VectorXd c(n + 1);
  c << qp.c, rho;
  // A violated row with a zero gradient cannot be moved by any step and would pin ξ at 1 (no progress on
  // the others): it is left out here (seen at samples whose support is only the fixed boundary
  // control points). It still counts in the merit and in the KKT test. (with_column leaves rows without
  // entries empty.)
  const SparseRows A = qp.A.with_column(-g.cwiseMax(0.0));
  Eigen::VectorXd b = qp.b;
  for (int i = 0; i < m; ++i)
    if (g[i] > 0.0 && qp.A.nonzeros(i) == 0) b[i] = std::numeric_limits<double>::max();
  Eigen::VectorXd lower(n + 1), upper(n + 1);
  lower << qp.lower, 0.0;
  upper << qp.upper, 1.0;
  const QpView e{H, c, A, b, lower, upper};
  QpResult r = solve_qp(e, options);
  ElasticResult out;
  out.xi = r.d.size() == n + 1 ? r.d[n] : 1.0;
  out.qp = r;
  out.qp.d = r.d.head(n);
  out.qp.mu_lower = r.mu_lower.head(n);
  out.qp.mu_upper = r.mu_upper.head(n);
  // active indices of the (n + 1)-variable QP mapped back to the n-variable numbering; ξ's bounds dropped
  out.qp.active.clear();
  for (int k : r.active) {
    if (k < m)
      out.qp.active.push_back(k);
    else if (k < m + n)
      out.qp.active.push_back(k);
    else if (k > m + n && k < m + 2 * n + 1)
      out.qp.active.push_back(k - 1);
  }
  return out;
}

}  // namespace knotspan::sqp
