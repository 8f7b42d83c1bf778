#include "planner/sqp/sqp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "planner/sqp/elastic.hpp"
#include "planner/sqp/merit.hpp"
#include "planner/sqp/partitioned_model.hpp"
#include "planner/sqp/qp.hpp"

namespace knotspan::sqp {

const char* sqp_status_name(SqpStatus s) {
  switch (s) {
    case SqpStatus::kConverged:
      return "CONVERGED";
    case SqpStatus::kStalled:
      return "STALLED_FEASIBLE";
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
// An elastic step with one slack that removes less than this share of the violation is solved again with
// slacks of their own for the worst rows (SqpOptions::row_slacks).
constexpr double kOwnSlacksBelow = 0.9;
// The step bound never shrinks below this (it would stall the iterates rather than protect them).
constexpr double kMinStepBound = 1e-4;
// Iterates the non-monotone line search looks back on. Measured with the tolerance-weighted merit (kitchen,
// default mode 64 x 3 / paper protocol 64 x 3, sqp): 4 -> 40.8 / 79.1 evaluations per plan, 8 -> 36.3 / 71.9,
// 12 -> 35.7 / 69.9 (20: 35.1 in default mode); every plan still judged by the same verdict. Strictly
// monotone (1) takes 53.3 in default mode.
constexpr int kNonMonotone = 12;

// The rows of one linearisation: which Nlp rows the QP holds, their values and Jacobian.
struct Linearisation {
  std::vector<int> rows;  // ascending Nlp rows
  Eigen::VectorXd g;      // g at those rows
  SparseRows J;           // rows.size() x n
};

class Loop {
 public:
  Loop(Nlp& nlp, const SqpOptions& o)
      : nlp_(nlp), o_(o), n_(nlp.num_variables()), m_(nlp.num_rows()), position_(m_, -1) {}

  // Elastic mode for lin: a slack of its own for each of the o_.row_slacks most violated rows (by their
  // weight in the merit; ties by row), one shared by the other violated rows.
  ElasticResult elastic(const QpView& qp, const Linearisation& lin, double rho) const {
    const int mq = static_cast<int>(lin.rows.size());
    Eigen::VectorXd w(mq);
    std::vector<int> violated;
    for (int k = 0; k < mq; ++k) {
      w[k] = merit_.weight_of(lin.rows[k]);
      if (lin.g[k] > 0.0) violated.push_back(k);
    }
    const int own = std::min(static_cast<int>(violated.size()), std::max(0, o_.row_slacks));
    std::partial_sort(violated.begin(), violated.begin() + own, violated.end(), [&](int a, int b) {
      const double va = w[a] * lin.g[a], vb = w[b] * lin.g[b];
      return va > vb || (va == vb && a < b);
    });
    std::vector<int> group(static_cast<std::size_t>(mq), 0);
    for (int r = 0; r < own; ++r) group[static_cast<std::size_t>(violated[r])] = r + 1;
    return solve_elastic(qp, lin.g, rho, w, group, own + 1, qp_options());
  }

  SqpResult run(const Eigen::VectorXd& z0, const SqpWarmStart* warm) {
    const Eigen::VectorXd& lo = nlp_.lower();
    const Eigen::VectorXd& up = nlp_.upper();
    const Eigen::VectorXd& c = nlp_.cost();
    Eigen::VectorXd z = z0.cwiseMax(lo).cwiseMin(up);
    Eigen::VectorXd g(m_), gt(m_);
    Linearisation lin, lint;
    SqpResult res;
    res.lambda.setZero(m_);
    auto finish = [&](SqpStatus s) {
      res.status = s;
      res.z = z;
      res.g = g;
      // Not for a stopped run (n^2 doubles, 18 MB at n = 1500, copied while the caller waits): nothing that
      // continues from one reads it, only the micro benchmark and tests of converged runs.
      if (s != SqpStatus::kStopped) res.warm.hessian = model_.matrix();
      res.warm.elements = model_.element_matrices();
      res.warm.active = active_;
      res.warm.penalty = merit_.penalty;
      res.warm.step_bound = delta_;
      res.stats = stats_;
      return std::move(res);  // once per run: its matrices are not copied again
    };
    std::vector<std::vector<int>> elements;
    for (int e = 0; o_.partitioned_model && e < nlp_.num_elements(); ++e)
      elements.push_back(nlp_.element_variables(e));
    if (nlp_.should_stop()) return finish(SqpStatus::kStopped);  // before the n x n model is assembled
    model_.reset(n_, o_.initial_hessian_scale, std::move(elements));
    merit_.set_weights(nlp_.tolerances());
    row_element_.assign(m_, 0);
    if (model_.num_elements() > 1)
      for (int i = 0; i < m_; ++i) row_element_[i] = nlp_.element_of_row(i);
    if (warm) model_.assign(warm->elements);
    delta_ = o_.initial_step_bound;
    if (warm) {
      active_ = warm->active;
      merit_.penalty = warm->penalty;
      if (warm->step_bound > 0.0) delta_ = warm->step_bound;
    }
    if (o_.relax_far_rows) nlp_.relax_far_rows(o_.activity, active_rows(active_));
    const bool finite_start = evaluate(z, g);
    if (nlp_.should_stop()) return finish(SqpStatus::kStopped);  // an evaluation may be cut short by it
    if (!finite_start) return finish(SqpStatus::kNonFinite);
    {
      const bool finite = linearise(g, active_rows(active_), lin);
      // A Jacobian cut short by the stop (finite differences check it per column) is not used.
      if (nlp_.should_stop()) return finish(SqpStatus::kStopped);
      if (!finite) return finish(SqpStatus::kNonFinite);
    }

    Eigen::MatrixXd H;
    Eigen::VectorXd b, qp_lower, qp_upper;
    // The QP reads lin's rows in place: lin stays the same object when it swaps contents with lint below.
    const QpView qp{H, c, lin.J, b, qp_lower, qp_upper};
    for (;;) {
      if (nlp_.should_stop()) return finish(SqpStatus::kStopped);
      if (stats_.iterations >= o_.max_iterations || stats_.evaluations >= o_.max_evaluations)
        return finish(SqpStatus::kIterationLimit);
      ++stats_.iterations;
      const int mq = static_cast<int>(lin.rows.size());
      stats_.qp_rows += mq;
      H = model_.matrix();
      b = -lin.g;
      qp_lower = (lo - z).cwiseMax(-delta_);
      qp_upper = (up - z).cwiseMin(delta_);
      double reached = 1.0;  // share of the violation the step's linearisation removes
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<int> warm_qp = to_qp(active_, lin);
      QpResult step = solve_qp(qp, qp_options(), &warm_qp);
      if (step.status != QpStatus::kInfeasible) {
        own_slacks_ = false;  // the elastic run, if any, is over
      } else {
        ++stats_.elastic_steps;
        stats_.qp_iterations += step.iterations;
        const double rho = o_.elastic_penalty * std::max(1.0, merit_.penalty);
        // Share of the ℓ1 violation a linearised step removes (1 − ξ unless rows were left out). Rows outside
        // the QP are not violated (they are below −activity · tolerance).
        const double before = merit_.violation(lin.g, lin.rows);
        const auto removed = [&](const ElasticResult& r) {
          return before > 0.0 ? 1.0 - merit_.violation(lin.g + lin.J.times(r.qp.d), lin.rows) / before : 1.0;
        };
        // One slack first; where it removes too little, slacks of their own for the worst rows, and so for
        // the rest of this elastic run (near feasibility one slack is enough and its QP the smallest).
        ElasticResult e;
        if (!own_slacks_) {
          e = solve_elastic(qp, lin.g, rho, qp_options());
          reached = removed(e);
          own_slacks_ = o_.row_slacks > 0 && reached < kOwnSlacksBelow;
        }
        if (own_slacks_) {
          ElasticResult r = elastic(qp, lin, rho);
          // Numerically the wider QP can break down (seen with multipliers ~1e12 after 60 elastic steps from a
          // random guess); the one-slack relaxation is the same problem with fewer columns.
          if (r.qp.status == QpStatus::kOptimal) {
            stats_.qp_iterations += e.qp.iterations;
            e = std::move(r);
          } else {
            stats_.qp_iterations += r.qp.iterations;
            if (e.qp.d.size() == 0) e = solve_elastic(qp, lin.g, rho, qp_options());
          }
          reached = removed(e);
        }
        step = std::move(e.qp);
      }
      stats_.qp_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      stats_.qp_iterations += step.iterations;
      if (step.status == QpStatus::kStopped) return finish(SqpStatus::kStopped);
      if (step.status != QpStatus::kOptimal) {
        if (std::getenv("KNOTSPAN_DEBUG_SQP"))
          std::fprintf(stderr, "sqp it %d: QP %s after %d iterations (%zu rows, elastic %d)\n", stats_.iterations,
                       qp_status_name(step.status), step.iterations, lin.rows.size(), stats_.elastic_steps);
        return finish(SqpStatus::kQpFailure);
      }
      active_ = to_nlp(step.active, lin);
      res.lambda.setZero(m_);
      for (int k = 0; k < mq; ++k) res.lambda[lin.rows[k]] = step.lambda[k];
      // Multipliers of the step bound are not the NLP's: a point where it binds is not a KKT point.
      res.mu_lower = step.mu_lower;
      res.mu_upper = step.mu_upper;
      for (int i = 0; i < n_; ++i) {
        if (lo[i] - z[i] < -delta_) res.mu_lower[i] = 0.0;
        if (up[i] - z[i] > delta_) res.mu_upper[i] = 0.0;
      }
      double decrease = -c.dot(step.d);
      if (step_bound_active(step.d)) {
        // The bounded step says nothing about optimality: the first-order decrease is that of the QP
        // without the step bound (one more QP, only near feasibility, where the test can pass).
        decrease = 1.0;
        // Skipped when it cannot pass: with q(d) = cᵀd + ½dᵀHd and H SPD, the unbounded minimiser has
        // −cᵀd ≥ −q(d_unbounded) ≥ −q(d_bounded), so a bounded model decrease above the tolerance already
        // says "not optimal" (the re-solve was a third of a K = 32 plan's QP work).
        const double model_decrease = -(c.dot(step.d) + 0.5 * step.d.dot(qp.H * step.d));
        const bool can_pass = model_decrease <= o_.kkt.optimality * std::max(1e-12, std::abs(c.dot(z)));
        if (can_pass && (g.array() <= nlp_.tolerances().array()).all()) {
          const auto t1 = std::chrono::steady_clock::now();
          const Eigen::VectorXd full_lower = lo - z, full_upper = up - z;
          const QpView full{H, c, lin.J, b, full_lower, full_upper};
          const QpResult r = solve_qp(full, qp_options(), &step.active);
          stats_.qp_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
          stats_.qp_iterations += r.iterations;
          if (r.status == QpStatus::kOptimal) decrease = -c.dot(r.d);
        }
      }
      res.kkt = kkt_report(o_.kkt, c, z, g, nlp_.tolerances(), lin.J.transpose_times(step.lambda),
                           step.lambda.dot(lin.g.cwiseAbs()), res.mu_lower, res.mu_upper, decrease);
      static const bool trace = std::getenv("KNOTSPAN_DEBUG_SQP") != nullptr;  // iterations on stderr
      const auto active_bounds = [&] {
        return static_cast<int>(
            std::count_if(step.active.begin(), step.active.end(), [&](int k) { return k >= mq; }));
      };
      if (trace)
        std::fprintf(stderr,
                     "sqp it %d f=%.6f primal=%.3g stat=%.3g comp=%.3g |d|=%.3g cd=%.3g qp_it=%d active=%zu "
                     "rows=%d reached=%.3g nu=%.3g evals=%d bounds=%d\n",
                     stats_.iterations, c.dot(z), res.kkt.primal, res.kkt.stationarity,
                     res.kkt.complementarity, step.d.norm(), c.dot(step.d), step.iterations,
                     step.active.size(), mq, reached, merit_.penalty, stats_.evaluations, active_bounds());
      if (res.kkt.converged) return finish(SqpStatus::kConverged);
      if (res.kkt.decrease <= o_.kkt.optimality && res.kkt.stationarity > o_.kkt.loose_stationarity &&
          model_.updates() > 0) {
        // A step too short to matter at a point that is not stationary: the model is over-curved.
        model_.reset();
        ++stats_.model_resets;
        continue;
      }
      if (res.kkt.primal_ok && res.kkt.stationarity <= o_.kkt.loose_stationarity) {
        const double f = c.dot(z);
        if (f < best_feasible_ * (1.0 - o_.kkt.optimality)) {
          best_feasible_ = f;
          stalled_ = 0;
        } else if (++stalled_ >= o_.stall_iterations) {
          return finish(SqpStatus::kStalled);
        }
      }
      // g stays as it is until the step is taken: its weighted violation once for every test below.
      const double violation = merit_.violation(g);
      if (reached <= kElasticNoProgress && violation > 0.0 && !res.kkt.primal_ok) {
        // Blocked inside the step bound (often only T can repair a far-off guess, and only by a long step):
        // widen it before calling the linearisation infeasible.
        if (delta_ < o_.max_step_bound) {
          delta_ = std::min(o_.max_step_bound, 4.0 * delta_);
          continue;
        }
        return finish(SqpStatus::kInfeasibleQp);
      }

      const Eigen::VectorXd& d = step.d;
      // Elastic multipliers are scaled by its penalty ρ, not estimates of the NLP's.
      if (reached == 1.0) merit_.update(step.lambda, lin.rows);
      const double cd = c.dot(d);
      double dphi = merit_.derivative(cd, violation, reached);
      // Raise the penalty when the step is no descent for φ, and in elastic mode always so far that the
      // violation it removes outweighs twice its objective change (there the multipliers cannot set it:
      // they carry the elastic penalty ρ).
      if ((!(dphi < 0.0) || reached < 1.0) && violation > 0.0 && reached > 0.0 &&
          merit_.penalty * reached * violation < 2.0 * std::abs(cd)) {
        // The step trades objective for feasibility beyond what the penalty values: raise it.
        merit_.penalty = std::max(merit_.penalty * 2.0, 2.0 * std::abs(cd) / (reached * violation));
        dphi = merit_.derivative(cd, violation, reached);
      }
      const double phi0 = c.dot(z) + merit_.penalty * violation;
      // Non-monotone reference (Grippo–Lampariello–Lucidi): the worst merit of the last few iterates, so a
      // step over a kink (a nearest obstacle or worst self pair that changes) is not cut back to nothing.
      double phi_ref = phi0;
      for (const auto& [f, v] : history_) phi_ref = std::max(phi_ref, f + merit_.penalty * v);
      // The new linearisation holds the rows with multipliers too, so the curvature pair below compares the
      // same rows at both points; those rows (and the ε-active ones) are the values needed exactly.
      std::vector<int> carried;
      for (int k = 0; k < mq; ++k)
        if (step.lambda[k] > 0.0) carried.push_back(lin.rows[k]);
      const std::vector<int> kept = active_rows(active_);
      carried.insert(carried.end(), kept.begin(), kept.end());
      if (o_.relax_far_rows) nlp_.relax_far_rows(o_.activity, carried);
      double alpha = 1.0;
      bool accepted = false;
      Eigen::VectorXd zt;
      while (dphi < 0.0 && alpha >= o_.min_step) {
        if (nlp_.should_stop()) return finish(SqpStatus::kStopped);
        if (stats_.evaluations >= o_.max_evaluations) return finish(SqpStatus::kIterationLimit);
        zt = (z + alpha * d).cwiseMax(lo).cwiseMin(up);
        const bool finite = evaluate(zt, gt);
        if (nlp_.should_stop()) return finish(SqpStatus::kStopped);  // gt may be cut short: z, g stand
        const double phi = finite ? merit_.value(c.dot(zt), gt) : std::numeric_limits<double>::infinity();
        if (finite && sufficient_decrease(phi_ref, dphi, alpha, phi)) {
          accepted = true;
          break;
        }
        alpha = finite ? backtrack(phi0, dphi, alpha, phi) : 0.5 * alpha;
      }
      if (trace) std::fprintf(stderr, "  alpha=%.3g accepted=%d\n", alpha, accepted);
      if (!accepted) {
        // A stale model gives steps the merit cannot follow: start the model afresh once before giving up.
        if (model_.updates() == 0) return finish(SqpStatus::kLineSearchFailure);
        model_.reset();
        ++stats_.model_resets;
        delta_ = std::max(kMinStepBound, 0.1 * delta_);
        continue;
      }
      const double reach = d.cwiseAbs().maxCoeff();
      if (alpha < 1.0)
        delta_ = std::max({kMinStepBound, alpha * reach, 0.5 * delta_});
      else if (reach >= 0.5 * delta_)
        delta_ = std::min(o_.max_step_bound, 2.0 * delta_);
      history_.push_back({c.dot(z), violation});
      if (static_cast<int>(history_.size()) > kNonMonotone) history_.erase(history_.begin());
      {
        const bool finite = linearise(gt, carried, lint);
        if (nlp_.should_stop()) {  // the accepted point, without the model update a cut Jacobian would spoil
          z = zt;
          g.swap(gt);
          return finish(SqpStatus::kStopped);
        }
        if (!finite) return finish(SqpStatus::kNonFinite);
      }
      if (reached == 1.0) {
        // The objective is linear: the Lagrangian's gradient change is the constraints' alone.
        // Elastic multipliers carry the elastic penalty ρ: their curvature pairs would wreck the model.
        const int ne = model_.num_elements();
        std::vector<Eigen::VectorXd> y(ne, Eigen::VectorXd::Zero(n_));
        std::vector<char> curved(ne, 0);
        index(lint);
        for (int k = 0; k < mq; ++k)
          if (step.lambda[k] > 0.0) {
            const int e = row_element_[lin.rows[k]];
            lint.J.add_row_difference(position_[lin.rows[k]], lin.J, k, step.lambda[k], y[e]);
            curved[e] = 1;
          }
        model_.update(zt - z, y, curved);
      }
      z = zt;
      g.swap(gt);
      std::swap(lin, lint);
    }
  }

 private:
  QpOptions qp_options() const {
    QpOptions q;
    q.feasibility_tol = o_.qp_feasibility_tol;
    q.stop = [this] { return nlp_.should_stop(); };
    return q;
  }
  bool step_bound_active(const Eigen::VectorXd& d) const { return d.cwiseAbs().maxCoeff() >= 0.999 * delta_; }
  bool evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& g) {
    ++stats_.evaluations;
    nlp_.values(z, g);
    return g.allFinite();
  }
  // The ε-active rows at g (the last evaluated point) plus `extra`, and their Jacobian.
  bool linearise(const Eigen::VectorXd& g, const std::vector<int>& extra, Linearisation& out) {
    const Eigen::VectorXd& tol = nlp_.tolerances();
    std::vector<char> take(m_, 0);
    for (int i = 0; i < m_; ++i) take[i] = g[i] >= -o_.activity * tol[i];
    for (int i : extra) take[i] = 1;
    out.rows.clear();
    for (int i = 0; i < m_; ++i)
      if (take[i]) out.rows.push_back(i);
    out.g.resize(static_cast<Eigen::Index>(out.rows.size()));
    for (std::size_t k = 0; k < out.rows.size(); ++k) out.g[static_cast<Eigen::Index>(k)] = g[out.rows[k]];
    nlp_.jacobian(out.rows, out.J);
    return out.J.all_finite();
  }
  // position_[row] = the row's index in lin (for the rows of lin; others untouched).
  void index(const Linearisation& lin) {
    for (std::size_t k = 0; k < lin.rows.size(); ++k) position_[lin.rows[k]] = static_cast<int>(k);
  }
  // The rows among an active set in Nlp numbering.
  std::vector<int> active_rows(const std::vector<int>& active) const {
    std::vector<int> rows;
    for (int k : active)
      if (k >= 0 && k < m_) rows.push_back(k);
    return rows;
  }
  // Active set: Nlp numbering (rows 0..m−1, bounds m + j, m + n + j) <-> the QP's over lin's rows.
  std::vector<int> to_qp(const std::vector<int>& active, const Linearisation& lin) {
    const int mq = static_cast<int>(lin.rows.size());
    std::fill(position_.begin(), position_.end(), -1);
    index(lin);
    std::vector<int> out;
    for (int k : active) {
      if (k >= 0 && k < m_) {
        if (position_[k] >= 0) out.push_back(position_[k]);
      } else if (k >= m_ && k < m_ + 2 * n_) {
        out.push_back(k - m_ + mq);
      }
    }
    return out;
  }
  std::vector<int> to_nlp(const std::vector<int>& active, const Linearisation& lin) const {
    const int mq = static_cast<int>(lin.rows.size());
    std::vector<int> out;
    for (int k : active) out.push_back(k < mq ? lin.rows[k] : k - mq + m_);
    return out;
  }

  Nlp& nlp_;
  const SqpOptions& o_;
  int n_, m_;
  std::vector<int> position_;
  PartitionedModel model_;
  std::vector<int> row_element_;  // element of each Nlp row
  Merit merit_;
  std::vector<int> active_;  // Nlp numbering
  SqpStats stats_;
  double delta_ = 1.0;  // step bound
  double best_feasible_ = std::numeric_limits<double>::infinity();
  bool own_slacks_ = false;  // this run of elastic steps gives the worst rows slacks of their own
  int stalled_ = 0;
  std::vector<std::pair<double, double>> history_;  // (objective, violation) of the last iterates
};

}  // namespace

SqpResult solve_sqp(Nlp& nlp, const Eigen::VectorXd& z0, const SqpOptions& options,
                    const SqpWarmStart* warm) {
  Loop loop(nlp, options);
  return loop.run(z0, warm);
}

}  // namespace knotspan::sqp
