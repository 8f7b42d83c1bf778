#include "planner/sqp/sqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "planner/sqp/elastic.hpp"
#include "planner/sqp/merit.hpp"
#include "planner/sqp/qp.hpp"
#include "planner/sqp/quasi_newton.hpp"

namespace knotspan::sqp {

const char* sqp_status_name(SqpStatus s) {
  switch (s) {
    case SqpStatus::kConverged:
      return "CONVERGED";
    case SqpStatus::kInfeasibleQp:
      return "INFEASIBLE_QP";
    case SqpStatus::kLineSearchFailure:
      return "LINE_SEARCH_FAILURE";
    case SqpStatus::kIterationLimit:
      return "ITERATION_LIMIT";
    case SqpStatus::kStopped:
      return "STOPPED";
    case SqpStatus::kNonFinite:
      return "NON_FINITE";
    case SqpStatus::kQpFailure:
      return "QP_FAILURE";
  }
  return "?";
}

namespace {

// Elastic mode that removes less than this share of the violation is stuck at a (local) minimum of the
// violation: the linearisation cannot reach the feasible set from here.
constexpr double kElasticNoProgress = 1e-6;

class Loop {
 public:
  Loop(Nlp& nlp, const SqpOptions& o) : nlp_(nlp), o_(o), n_(nlp.num_variables()), m_(nlp.num_rows()) {}

  SqpResult run(const Eigen::VectorXd& z0, const SqpWarmStart* warm) {
    const Eigen::VectorXd& lo = nlp_.lower();
    const Eigen::VectorXd& up = nlp_.upper();
    const Eigen::VectorXd& c = nlp_.cost();
    Eigen::VectorXd z = z0.cwiseMax(lo).cwiseMin(up);
    Eigen::VectorXd g(m_), gt(m_);
    Eigen::MatrixXd J(m_, n_), Jt(m_, n_);
    SqpResult res;
    auto finish = [&](SqpStatus s) {
      res.status = s;
      res.z = z;
      res.g = g;
      res.warm.hessian = model_.matrix();
      res.warm.active = active_;
      res.warm.penalty = merit_.penalty;
      res.stats = stats_;
      return res;
    };
    model_.reset(n_, o_.initial_hessian_scale);
    if (warm && warm->hessian.rows() == n_ && warm->hessian.cols() == n_) model_.assign(warm->hessian);
    if (warm) {
      active_ = warm->active;
      merit_.penalty = warm->penalty;
    }
    if (!evaluate(z, g, &J)) return finish(SqpStatus::kNonFinite);

    QpProblem qp;
    qp.c = c;
    for (;;) {
      if (nlp_.should_stop()) return finish(SqpStatus::kStopped);
      if (stats_.iterations >= o_.max_iterations || stats_.evaluations >= o_.max_evaluations)
        return finish(SqpStatus::kIterationLimit);
      ++stats_.iterations;
      qp.H = model_.matrix();
      qp.A = J;
      qp.b = -g;
      qp.lower = lo - z;
      qp.upper = up - z;
      double reached = 1.0;  // share of the violation the step's linearisation removes
      const auto t0 = std::chrono::steady_clock::now();
      QpResult step = solve_qp(qp, {}, &active_);
      if (step.status == QpStatus::kInfeasible) {
        ++stats_.elastic_steps;
        stats_.qp_iterations += step.iterations;
        ElasticResult e = solve_elastic(qp, g, o_.elastic_penalty * std::max(1.0, merit_.penalty));
        step = std::move(e.qp);
        reached = 1.0 - e.xi;
      }
      stats_.qp_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      stats_.qp_iterations += step.iterations;
      if (step.status != QpStatus::kOptimal) return finish(SqpStatus::kQpFailure);
      active_ = step.active;
      res.lambda = step.lambda;
      res.mu_lower = step.mu_lower;
      res.mu_upper = step.mu_upper;
      res.kkt = kkt_report(o_.kkt, c, z, g, nlp_.tolerances(), J, step.lambda, step.mu_lower, step.mu_upper);
      if (res.kkt.converged) return finish(SqpStatus::kConverged);
      if (reached <= kElasticNoProgress && Merit::violation(g) > 0.0 && !res.kkt.primal_ok)
        return finish(SqpStatus::kInfeasibleQp);

      const Eigen::VectorXd& d = step.d;
      merit_.update(step.lambda);
      const double cd = c.dot(d);
      const double phi0 = merit_.value(c.dot(z), g);
      double dphi = merit_.derivative(cd, g, reached);
      if (!(dphi < 0.0) && Merit::violation(g) > 0.0 && reached > 0.0) {
        // The step trades objective for feasibility beyond what the penalty values: raise it.
        merit_.penalty =
            std::max(merit_.penalty * 10.0, 2.0 * std::abs(cd) / (reached * Merit::violation(g)));
        dphi = merit_.derivative(cd, g, reached);
      }
      double alpha = 1.0;
      bool accepted = false, with_jacobian = false;
      while (dphi < 0.0 && alpha >= o_.min_step) {
        if (nlp_.should_stop()) return finish(SqpStatus::kStopped);
        if (stats_.evaluations >= o_.max_evaluations) return finish(SqpStatus::kIterationLimit);
        const Eigen::VectorXd zt = (z + alpha * d).cwiseMax(lo).cwiseMin(up);
        // The full step is accepted most of the time: take its Jacobian with the values (one call).
        with_jacobian = alpha == 1.0;
        const bool finite = evaluate(zt, gt, with_jacobian ? &Jt : nullptr);
        const double phi = finite ? merit_.value(c.dot(zt), gt) : std::numeric_limits<double>::infinity();
        if (finite && sufficient_decrease(phi0, dphi, alpha, phi)) {
          accepted = true;
          break;
        }
        alpha = finite ? backtrack(phi0, dphi, alpha, phi) : 0.5 * alpha;
      }
      if (!accepted) {
        // A stale model gives steps the merit cannot follow: start the model afresh once before giving up.
        if (model_.updates() == 0) return finish(SqpStatus::kLineSearchFailure);
        model_.reset();
        ++stats_.model_resets;
        continue;
      }
      const Eigen::VectorXd zt = (z + alpha * d).cwiseMax(lo).cwiseMin(up);
      if (!with_jacobian && !evaluate(zt, gt, &Jt)) return finish(SqpStatus::kNonFinite);
      // The objective is linear: the Lagrangian's gradient change is the constraints' alone.
      const Eigen::VectorXd y = (Jt - J).transpose() * step.lambda;
      model_.update(zt - z, y);
      z = zt;
      g.swap(gt);
      J.swap(Jt);
    }
  }

 private:
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g, Eigen::MatrixXd* J) {
    ++stats_.evaluations;
    return nlp_.evaluate(z, g, J) && g.allFinite() && (!J || J->allFinite());
  }

  Nlp& nlp_;
  const SqpOptions& o_;
  int n_, m_;
  QuasiNewton model_;
  Merit merit_;
  std::vector<int> active_;
  SqpStats stats_;
};

}  // namespace

SqpResult solve_sqp(Nlp& nlp, const Eigen::VectorXd& z0, const SqpOptions& options,
                    const SqpWarmStart* warm) {
  Loop loop(nlp, options);
  return loop.run(z0, warm);
}

}  // namespace knotspan::sqp
