#pragma once
// The KKT certificate of a plan: checked at the plan's z from the problem alone, never from a solver's
// multipliers or estimates. At z, every row g_i(z) <= 0 of the problem (against the solver limits the plan
// was solved for) is evaluated; the rows within the active tolerance, and the box bounds z sits on, are
// given the best least-squares NON-NEGATIVE multipliers (planner/util/nnls.hpp) for
//   grad T + sum_i lambda_i grad g_i + sum_upper mu_j e_j - sum_lower mu_j e_j = 0,
// each multiplier also charged its share of the complementarity (lambda_i |g_i| / T),
// and the residuals are reported beside their tolerances (planner/problem/certificate_tolerances.hpp).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "planner/problem/certificate_tolerances.hpp"
#include "planner/problem/trajectory_problem.hpp"
#include "planner/util/deadline.hpp"

namespace knotspan {

struct KktCertificate {
  bool evaluated = false;  // false: not checked (a plan that failed the verdict needs no certificate)
  bool holds = false;      // every residual within its tolerance
  double stationarity = std::numeric_limits<double>::quiet_NaN();  // ||grad L||_2 / ||grad T||_2
  double stationarity_tol = kCertificateTolerances.stationarity;
  double complementarity = std::numeric_limits<double>::quiet_NaN();  // sum lambda_i |g_i| / T
  double complementarity_tol = kCertificateTolerances.complementarity;
  double primal = std::numeric_limits<double>::quiet_NaN();  // max_i g_i / tol_i over every row
  double primal_tol = 1.0;
  int active_rows = 0;                    // rows given a multiplier (within the active tolerance)
  std::vector<std::string> bound_active;  // box bounds z sits on, e.g. "T lower", "q[elbow_joint] c7 upper"
  std::string not_checked;                // why evaluated is false for a plan that was offered (else empty)
};

// The dense least-squares work of one multiplier fit, (variables + columns) x columns^2, above which a
// plan is not certified (~0.1 s a solve on the project's machine; K = 64 with 6 joints fits, K = 128 not).
inline constexpr double kMaxCertificateWork = 1e8;

// The arithmetic of the certificate on given derivatives (n variables, m active constraints), for tests and
// the problem-level check below: `gradients` n x m holds each active constraint's gradient as a column
// (a bound as +-e_j), `slack` its |g| (0 for a bound), `objective` the value the complementarity is
// relative to, `primal` the worst scaled row.
// By `deadline` (else evaluated false: not checked).
KktCertificate kkt_residuals(const Eigen::VectorXd& objective_gradient, const Eigen::MatrixXd& gradients,
                             const Eigen::VectorXd& slack, double objective, double primal,
                             const CertificateTolerances& tol = kCertificateTolerances,
                             const Deadline& deadline = {});

// The certificate of z for min T over `problem`, with box bounds `lower`/`upper` per z entry (+-HUGE_VAL:
// none) as the solver had them. Rows are differentiated by the analytic strategy (exact derivatives).
// Stops at `deadline`, unchecked (evaluated false).
KktCertificate kkt_certificate(const TrajectoryProblem& problem, const std::vector<double>& z,
                               const std::vector<double>& lower, const std::vector<double>& upper,
                               const CertificateTolerances& tol = kCertificateTolerances,
                               const Deadline& deadline = {});

}  // namespace knotspan
