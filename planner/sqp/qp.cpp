#include "planner/sqp/qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/sqp/inverse_factor.hpp"
#include "planner/sqp/plane_rotation.hpp"
#include "planner/sqp/sparse_rows.hpp"

namespace knotspan::sqp {

const char* qp_status_name(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible QP";
    case QpStatus::kIterationLimit:
      return "QP iteration limit";
    case QpStatus::kNotConvex:
      return "QP Hessian not positive definite";
    case QpStatus::kStopped:
      return "QP stopped";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A new normal whose component outside the span of the active normals is below this share of its length is
// linearly dependent on them (no primal step possible).
constexpr double kDependent = 1e-10;
// Dual step entries below this are treated as zero (no multiplier would reach zero).
constexpr double kDualZero = 1e-14;

// All constraints in "GI form" nᵀd >= β: rows are −A_i d >= −b_i, lower bounds e_jᵀd >= l_j, upper bounds
// −e_jᵀd >= −u_j.
class DualActiveSet {
 public:
  DualActiveSet(const QpView& qp, const QpOptions& o)
      : qp_(qp),
        n_(static_cast<int>(qp.c.size())),
        m_(qp.A.rows()),
        tol_(o.feasibility_tol),
        stop_(o.stop),
        rows_(qp.A) {
    max_iter_ = o.max_iterations > 0 ? o.max_iterations : 10 * (m_ + 2 * n_) + 10;
    in_active_.assign(m_ + 2 * n_, 0);
    // Constraints that some d can violate. An all-zero row with b >= 0 holds for every d (the SQP's
    // placeholders for rows it left out): it costs nothing from here on. With b < 0 it is kept, and reported
    // infeasible the first time it is chosen.
    candidates_.reserve(m_ + 2 * n_);
    for (int k = 0; k < m_; ++k)
      if (rows_.nonzeros(k) > 0 || qp.b[k] < 0.0) candidates_.push_back(k);
    for (int k = m_; k < m_ + 2 * n_; ++k)
      if (exists(k)) candidates_.push_back(k);
  }

  QpResult run(const std::vector<int>* warm) {
    QpResult r;
    if (ask_stop()) {
      r.status = QpStatus::kStopped;
      return finish(r);
    }
    // J = L⁻ᵀ, so J Jᵀ = H⁻¹; later columns are rotated so that Jᵀ N_A = [R; 0].
    const FactorStatus factor = inverse_cholesky_factor(qp_.H, J_, stop_);
    if (factor != FactorStatus::kDone) {
      r.status = factor == FactorStatus::kStopped ? QpStatus::kStopped : QpStatus::kNotConvex;
      return finish(r);
    }
    R_.setZero(n_, n_);
    u_.setZero(n_ + 1);
    x0_ = -(J_ * (J_.transpose() * qp_.c));
    x_ = x0_;
    floor_.setConstant(m_, -kInf);
    if (warm) warm_start(*warm);
    r.status = warm && ask_stop() ? QpStatus::kStopped : main_loop();
    return finish(r);
  }

 private:
  int total() const { return m_ + 2 * n_; }
  bool exists(int k) const {
    if (k < 0 || k >= total()) return false;
    if (k < m_) return true;
    return std::isfinite(k < m_ + n_ ? qp_.lower[k - m_] : qp_.upper[k - m_ - n_]);
  }
  double beta(int k) const {
    if (k < m_) return -qp_.b[k];
    if (k < m_ + n_) return qp_.lower[k - m_];
    return -qp_.upper[k - m_ - n_];
  }
  // An all-zero row with b < 0 counts as violated by |b| (there is no normal to scale by).
  double normal_norm(int k) const { return k < m_ && rows_.norm(k) > 0.0 ? rows_.norm(k) : 1.0; }
  // nᵀv
  double dot(int k, const Eigen::VectorXd& v) const {
    if (k < m_) return -rows_.dot(k, v);
    if (k < m_ + n_) return v[k - m_];
    return -v[k - m_ - n_];
  }
  double slack(int k) const { return dot(k, x_) - beta(k); }
  // Jᵀn
  void project(int k, Eigen::VectorXd& d) const {
    if (k < m_) {
      rows_.transpose_times_row(J_, k, d);
      d = -d;
    } else if (k < m_ + n_)
      d = J_.row(k - m_).transpose();
    else
      d = -J_.row(k - m_ - n_).transpose();
  }

  // Columns i and i + 1 of J rotated (O(n) per rotation, n − q rotations per addition).
  void rotate_columns(int i, double c, double s) {
    rotate_pair(J_.col(i).data(), J_.col(i + 1).data(), n_, c, s);
  }

  // Makes constraint k active; d = Jᵀn_k (rotated in place).
  void add(int k, Eigen::VectorXd& d, double multiplier) {
    for (int i = n_ - 1; i > q_; --i) {
      double c, s;
      givens(d[i - 1], d[i], c, s);
      if (s == 0.0) continue;
      d[i - 1] = c * d[i - 1] + s * d[i];
      d[i] = 0.0;
      rotate_columns(i - 1, c, s);
    }
    R_.col(q_).head(q_ + 1) = d.head(q_ + 1);
    u_[q_] = multiplier;
    active_.push_back(k);
    in_active_[k] = 1;
    ++q_;
  }

  // Removes the active constraint at position pos, restoring R to upper triangular by Givens rotations.
  void drop(int pos) {
    in_active_[active_[pos]] = 0;
    active_.erase(active_.begin() + pos);
    for (int j = pos; j < q_ - 1; ++j) {
      R_.col(j) = R_.col(j + 1);
      u_[j] = u_[j + 1];
    }
    R_.col(q_ - 1).setZero();
    u_[q_ - 1] = 0.0;
    --q_;
    for (int j = pos; j < q_; ++j) {
      double c, s;
      givens(R_(j, j), R_(j + 1, j), c, s);
      if (s == 0.0) continue;
      for (int col = j; col < q_; ++col) {
        const double a = R_(j, col), b = R_(j + 1, col);
        R_(j, col) = c * a + s * b;
        R_(j + 1, col) = -s * a + c * b;
      }
      R_(j + 1, j) = 0.0;
      rotate_columns(j, c, s);
    }
  }

  // x and u for the active set taken as equalities: u = −(RᵀR)⁻¹ s_A(x0), x = x0 + J₁Ru.
  void equality_point() {
    floor_.setConstant(m_, -kInf);  // x moves by any amount
    Eigen::VectorXd s(q_);
    x_ = x0_;
    for (int i = 0; i < q_; ++i) s[i] = -slack(active_[i]);
    const auto Rq = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>();
    Eigen::VectorXd w = Rq.transpose().solve(s);
    u_.head(q_) = Rq.solve(w);
    x_ = x0_ + J_.leftCols(q_) * w;  // J₁ R u = J₁ w
  }

  // Adds k as an equality of the warm start unless its normal depends on the active ones (or q = n).
  bool add_guess(int k, Eigen::VectorXd& d) {
    if (in_active_[k] || q_ >= n_) return false;
    project(k, d);
    if (d.tail(n_ - q_).norm() <= kDependent * std::max(d.norm(), 1e-300)) return false;
    add(k, d, 0.0);
    return true;
  }

  // The guessed active set (all-zero rows and absent bounds ignored) taken as equalities, then made dual
  // feasible by dropping the most negative multiplier until none is left; the dual loop finishes from there.
  void warm_start(const std::vector<int>& warm) {
    Eigen::VectorXd d(n_);
    int tried = 0;
    for (int k : warm) {
      if ((++tried & 15) == 0 && ask_stop()) return;
      if (exists(k) && (k >= m_ || rows_.nonzeros(k) > 0)) add_guess(k, d);
    }
    if (q_ == 0) return;
    equality_point();
    // Dual feasibility: drop the most negative multiplier until none is left.
    while (q_ > 0) {
      int worst = -1;
      double most = -kDualZero;
      for (int i = 0; i < q_; ++i)
        if (u_[i] < most) {
          most = u_[i];
          worst = i;
        }
      if (worst < 0 || stopped()) break;
      drop(worst);
      ++iterations_;
      equality_point();
    }
    for (int i = 0; i < q_; ++i) u_[i] = std::max(u_[i], 0.0);
  }

  // The most violated constraint at x (scaled violation below −tol), or −1. A row's scaled slack moves by at
  // most |Δx| when x moves by Δx (its normal is divided by its norm), so a row whose slack, when last
  // computed, exceeded the distance x has travelled since (drift_, the sum of the primal steps' lengths)
  // cannot have become violated and is not recomputed; its bound is kept as floor_ = slack + drift at that
  // time. The rows that are computed get the same value as a product of all rows would give, so the choice
  // is the same. The margin covers the rounding of a row product and of floor − drift (1e-12 relative to x's
  // size and to the drift, far above either and far below tol).
  int most_violated() {
    const double margin = 1e-12 * (1.0 + x_.cwiseAbs().maxCoeff() + drift_);
    int p = -1;
    double worst = -tol_;
    for (int k : candidates_) {
      if (in_active_[k]) continue;
      double v;
      if (k < m_) {
        if (floor_[k] - drift_ > margin) continue;
        v = (qp_.b[k] - rows_.dot(k, x_)) / normal_norm(k);
        floor_[k] = v + drift_;
      } else {
        v = slack(k);
      }
      if (v < worst) {
        worst = v;
        p = k;
      }
    }
    return p;
  }

  QpStatus main_loop() {
    Eigen::VectorXd d(n_), z(n_), r(n_);
    while (true) {
      const int p = most_violated();
      if (p < 0) return QpStatus::kOptimal;
      double up = 0.0;  // multiplier of p
      while (true) {
        if (++iterations_ > max_iter_) return QpStatus::kIterationLimit;
        if (stopped()) return QpStatus::kStopped;
        project(p, d);
        z.noalias() = J_.rightCols(n_ - q_) * d.tail(n_ - q_);
        if (q_ > 0) r.head(q_) = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>().solve(d.head(q_));
        // Partial (dual) step: the largest t before an active multiplier reaches zero.
        double t1 = kInf;
        int k_drop = -1;
        for (int i = 0; i < q_; ++i)
          if (r[i] > kDualZero && u_[i] / r[i] < t1) {
            t1 = u_[i] / r[i];
            k_drop = i;
          }
        // Full (primal) step: until p holds with equality.
        const double zn = d.tail(n_ - q_).squaredNorm();
        const bool dependent = std::sqrt(zn) <= kDependent * std::max(d.norm(), 1e-300);
        const double t2 = dependent ? kInf : std::max(0.0, -slack(p)) / zn;
        if (!std::isfinite(t1) && !std::isfinite(t2)) {
          blocking_ = p;
          return QpStatus::kInfeasible;
        }
        const double t = std::min(t1, t2);
        if (std::isfinite(t2)) {
          x_ += t * z;
          drift_ += t * z.norm();
        }
        for (int i = 0; i < q_; ++i) u_[i] = std::max(0.0, u_[i] - t * r[i]);
        up += t;
        if (t2 <= t1) {
          add(p, d, up);
          break;
        }
        u_[k_drop] = 0.0;
        drop(k_drop);
      }
    }
  }

  QpResult& finish(QpResult& r) {
    r.iterations = iterations_;
    r.blocking = blocking_;
    r.d = x_.size() == n_ ? x_ : Eigen::VectorXd::Zero(n_);
    r.lambda.setZero(m_);
    r.mu_lower.setZero(n_);
    r.mu_upper.setZero(n_);
    r.active = active_;
    for (int i = 0; i < q_; ++i) {
      const int k = active_[i];
      if (k < m_)
        r.lambda[k] = u_[i];
      else if (k < m_ + n_)
        r.mu_lower[k - m_] = u_[i];
      else
        r.mu_upper[k - m_ - n_] = u_[i];
    }
    r.objective = 0.5 * r.d.dot(qp_.H * r.d) + qp_.c.dot(r.d);
    return r;
  }

  bool ask_stop() const { return stop_ && stop_(); }
  // Every 16th active-set change asks the stop hook (a clock read is ~1 % of one change at n = 60).
  bool stopped() const { return (iterations_ & 15) == 0 && ask_stop(); }

  const QpView qp_;  // references only
  int n_, m_;
  double tol_;
  const std::function<bool()>& stop_;
  int max_iter_ = 0;
  const SparseRows& rows_;
  std::vector<int> candidates_;
  Eigen::MatrixXd J_, R_;
  Eigen::VectorXd u_, x_, x0_;
  // most_violated(): lower bounds (plus drift_ when computed) on the rows' scaled slacks, and the length of
  // the path x has taken since.
  Eigen::VectorXd floor_;
  double drift_ = 0.0;
  std::vector<int> active_;
  std::vector<char> in_active_;  // char, not bool: read for every candidate of every search
  int q_ = 0;
  int iterations_ = 0;
  int blocking_ = -1;
};

}  // namespace

QpResult solve_qp(const QpView& qp, const QpOptions& options, const std::vector<int>* warm) {
  DualActiveSet solver(qp, options);
  return solver.run(warm);
}

QpResult solve_qp(const QpProblem& qp, const QpOptions& options, const std::vector<int>* warm) {
  const SparseRows rows(qp.A);
  return solve_qp(QpView{qp.H, qp.c, rows, qp.b, qp.lower, qp.upper}, options, warm);
}

KktResiduals kkt_residuals(const QpProblem& qp, const QpResult& r) {
  const SparseRows rows(qp.A);
  return kkt_residuals(QpView{qp.H, qp.c, rows, qp.b, qp.lower, qp.upper}, r);
}

KktResiduals kkt_residuals(const QpView& qp, const QpResult& r) {
  KktResiduals k;
  const Eigen::VectorXd grad = qp.H * r.d + qp.c + qp.A.transpose_times(r.lambda) - r.mu_lower + r.mu_upper;
  k.stationarity = grad.size() ? grad.cwiseAbs().maxCoeff() : 0.0;
  auto upd = [](double& v, double x) { v = std::max(v, x); };
  for (int i = 0; i < qp.A.rows(); ++i) {
    const double g = qp.A.dot(i, r.d) - qp.b[i];
    upd(k.primal, g);
    upd(k.dual, -r.lambda[i]);
    upd(k.complementarity, std::abs(r.lambda[i] * g));
  }
  for (int j = 0; j < qp.c.size(); ++j) {
    if (std::isfinite(qp.lower[j])) {
      upd(k.primal, qp.lower[j] - r.d[j]);
      upd(k.complementarity, std::abs(r.mu_lower[j] * (r.d[j] - qp.lower[j])));
    } else {
      upd(k.dual, std::abs(r.mu_lower[j]));
    }
    if (std::isfinite(qp.upper[j])) {
      upd(k.primal, r.d[j] - qp.upper[j]);
      upd(k.complementarity, std::abs(r.mu_upper[j] * (qp.upper[j] - r.d[j])));
    } else {
      upd(k.dual, std::abs(r.mu_upper[j]));
    }
    upd(k.dual, -r.mu_lower[j]);
    upd(k.dual, -r.mu_upper[j]);
  }
  return k;
}

}  // namespace knotspan::sqp
