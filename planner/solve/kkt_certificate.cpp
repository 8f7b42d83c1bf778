#include "planner/solve/kkt_certificate.hpp"

#include <algorithm>
#include <cmath>

#include "planner/gradients/sample_rows.hpp"
#include "planner/solve/sqp_callback.hpp"
#include "planner/sqp/sparse_rows.hpp"
#include "planner/util/nnls.hpp"

namespace knotspan {

// The certificate's active window is the solver's acceptance tolerance (certificate_tolerances.hpp).
static_assert(kCertificateTolerances.normalised_row == kAcceptNormalised);
static_assert(kCertificateTolerances.clearance_m == kAcceptClearance_m);

KktCertificate kkt_residuals(const Eigen::VectorXd& grad_f, const Eigen::MatrixXd& G, const Eigen::VectorXd& slack,
                             double objective, double primal, const CertificateTolerances& tol,
                             const Deadline& deadline) {
  KktCertificate c;
  c.evaluated = true;
  c.stationarity_tol = tol.stationarity;
  c.complementarity_tol = tol.complementarity;
  c.primal = primal;
  c.active_rows = static_cast<int>(G.cols());
  const double gnorm = std::max(1e-300, grad_f.norm());
  if (G.cols() == 0) {
    c.stationarity = grad_f.norm() / gnorm;
    c.complementarity = 0.0;
  } else {
    // Many rows can explain the same gradient (neighbouring samples of one binding limit): the fit also
    // charges each multiplier its complementarity, (lambda_i |g_i| / T)^2 beside the squared residual,
    // so it leans on the tight rows. Any non-negative lambda that meets the tolerances proves them.
    const double f = std::max(1e-300, std::abs(objective));
    const Eigen::Index n = G.rows(), m = G.cols();
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + m, m);
    A.topRows(n) = G;
    A.bottomRows(m).diagonal() = slack.cwiseAbs() / f;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n + m);
    b.head(n) = -grad_f;
    const NnlsResult fit = nnls(A, b, 1e-12, deadline);
    if (fit.stopped) return KktCertificate{};
    c.stationarity = (G * fit.x + grad_f).norm() / gnorm;
    c.complementarity = fit.x.dot(slack.cwiseAbs()) / f;
  }
  c.holds = std::isfinite(c.primal) && c.primal <= c.primal_tol && c.stationarity <= c.stationarity_tol &&
            c.complementarity <= c.complementarity_tol;
  return c;
}

KktCertificate kkt_certificate(const TrajectoryProblem& problem, const std::vector<double>& z,
                               const std::vector<double>& lower, const std::vector<double>& upper,
                               const CertificateTolerances& tol, const Deadline& deadline) {
  const int nz = problem.num_z(), R = problem.rows_per_sample();
  const RowLayout& L = problem.layout();
  SampleRows rows(Method::kAnalytic, problem, problem.solver_limits());
  std::vector<double> g(static_cast<std::size_t>(rows.num_rows()));
  rows.values(z.data(), g.data());
  double primal = -HUGE_VAL;
  std::vector<int> active;
  std::vector<double> slack;
  for (int i = 0; i < rows.num_rows(); ++i) {
    const double t = L.is_collision(i % R) ? tol.clearance_m : tol.normalised_row;
    if (!std::isfinite(g[i])) {
      primal = HUGE_VAL;
      continue;
    }
    primal = std::max(primal, g[i] / t);
    if (g[i] >= -t) {
      active.push_back(i);
      slack.push_back(std::abs(g[i]));
    }
  }
  std::vector<int> bound_col;
  std::vector<double> bound_sign;
  std::vector<std::string> bound_names;
  for (int k = 0; k < nz; ++k) {
    const double near = tol.bound_activity * std::max(1.0, std::abs(z[k]));
    auto name = [&](const char* side) {
      if (k == problem.t_index()) return std::string("T ") + side;
      const int j = k / problem.num_mutable(), c = k % problem.num_mutable() + kBoundaryControls;
      return "q[" + problem.robot().bodies[j].joint_name + "] c" + std::to_string(c) + " " + side;
    };
    if (std::isfinite(lower[k]) && z[k] - lower[k] <= near) {
      bound_col.push_back(k);
      bound_sign.push_back(-1.0);
      bound_names.push_back(name("lower"));
    } else if (std::isfinite(upper[k]) && upper[k] - z[k] <= near) {
      bound_col.push_back(k);
      bound_sign.push_back(1.0);
      bound_names.push_back(name("upper"));
    }
  }
  const int m = static_cast<int>(active.size()), nb = static_cast<int>(bound_col.size());
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nz, m + nb);
  const double k = std::min(m + nb, nz), work = (nz + m + nb) * k * k;
  if (work > kMaxCertificateWork) {
    KktCertificate none;
    none.not_checked = "too large to certify (" + std::to_string(m + nb) + " active rows and bounds of " +
                       std::to_string(nz) + " variables)";
    return none;
  }
  auto out_of_time = [] {
    KktCertificate none;
    none.not_checked = "out of time (the call's limit, or as long as the plan took)";
    return none;
  };
  if (deadline.passed()) return out_of_time();
  if (m > 0) {
    sqp::SparseRows J;
    rows.jacobian(active, J);
    G.leftCols(m) = J.to_dense().transpose();
  }
  Eigen::VectorXd s = Eigen::VectorXd::Zero(m + nb);
  for (int k = 0; k < m; ++k) s[k] = slack[k];
  for (int b = 0; b < nb; ++b) G(bound_col[b], m + b) = bound_sign[b];
  const Eigen::VectorXd grad_f = Eigen::VectorXd::Unit(nz, problem.t_index());
  KktCertificate c = kkt_residuals(grad_f, G, s, z[problem.t_index()], primal, tol, deadline);
  if (!c.evaluated) return out_of_time();
  c.active_rows = m;
  c.bound_active = std::move(bound_names);
  if (!G.allFinite()) c.holds = false;
  return c;
}

}  // namespace knotspan
