#include "planner/sqp/qp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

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
  DualActiveSet(const QpProblem& qp, const QpOptions& o)
      : qp_(qp),
        n_(static_cast<int>(qp.c.size())),
        m_(static_cast<int>(qp.A.rows())),
        tol_(o.feasibility_tol) {
    max_iter_ = o.max_iterations > 0 ? o.max_iterations : 10 * (m_ + 2 * n_) + 10;
    row_norm_ = qp.A.rowwise().norm();
    in_active_.assign(m_ + 2 * n_, false);
  }

  QpResult run(const std::vector<int>* warm) {
    QpResult r;
    Eigen::LLT<Eigen::MatrixXd> llt(qp_.H);
    if (llt.info() != Eigen::Success) {
      r.status = QpStatus::kNotConvex;
      return finish(r);
    }
    // J = L⁻ᵀ, so J Jᵀ = H⁻¹; later columns are rotated so that Jᵀ N_A = [R; 0].
    J_ = llt.matrixU().solve(Eigen::MatrixXd::Identity(n_, n_));
    R_.setZero(n_, n_);
    u_.setZero(n_ + 1);
    x0_ = -(J_ * (J_.transpose() * qp_.c));
    x_ = x0_;
    if (warm) warm_start(*warm);
    r.status = main_loop();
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
  double normal_norm(int k) const { return k < m_ ? row_norm_[k] : 1.0; }
  // nᵀv
  double dot(int k, const Eigen::VectorXd& v) const {
    if (k < m_) return -qp_.A.row(k).dot(v);
    if (k < m_ + n_) return v[k - m_];
    return -v[k - m_ - n_];
  }
  double slack(int k) const { return dot(k, x_) - beta(k); }
  // Jᵀn
  void project(int k, Eigen::VectorXd& d) const {
    if (k < m_)
      d.noalias() = -(J_.transpose() * qp_.A.row(k).transpose());
    else if (k < m_ + n_)
      d = J_.row(k - m_).transpose();
    else
      d = -J_.row(k - m_ - n_).transpose();
  }

  static void givens(double a, double b, double& c, double& s) {
    const double h = std::hypot(a, b);
    if (h == 0.0) {
      c = 1.0;
      s = 0.0;
    } else {
      c = a / h;
      s = b / h;
    }
  }
  void rotate_columns(int i, double c, double s) {
    for (int r = 0; r < n_; ++r) {
      const double a = J_(r, i), b = J_(r, i + 1);
      J_(r, i) = c * a + s * b;
      J_(r, i + 1) = -s * a + c * b;
    }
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
    in_active_[k] = true;
    ++q_;
  }

  // Removes the active constraint at position pos, restoring R to upper triangular by Givens rotations.
  void drop(int pos) {
    in_active_[active_[pos]] = false;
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
    Eigen::VectorXd s(q_);
    x_ = x0_;
    for (int i = 0; i < q_; ++i) s[i] = -slack(active_[i]);
    const auto Rq = R_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>();
    Eigen::VectorXd w = Rq.transpose().solve(s);
    u_.head(q_) = Rq.solve(w);
    x_ = x0_ + J_.leftCols(q_) * w;  // J₁ R u = J₁ w
  }

  void warm_start(const std::vector<int>& warm) {
    Eigen::VectorXd d(n_);
    for (int k : warm) {
      if (!exists(k) || in_active_[k] || q_ >= n_) continue;
      project(k, d);
      if (d.tail(n_ - q_).norm() <= kDependent * std::max(d.norm(), 1e-300)) continue;
      add(k, d, 0.0);
    }
    if (q_ == 0) return;
    equality_point();
    // Dual feasibility first: drop the most negative multiplier until none is left.
    while (q_ > 0) {
      int worst = -1;
      double most = -kDualZero;
      for (int i = 0; i < q_; ++i)
        if (u_[i] < most) {
          most = u_[i];
          worst = i;
        }
      if (worst < 0) break;
      drop(worst);
      ++iterations_;
      equality_point();
    }
    for (int i = 0; i < q_; ++i) u_[i] = std::max(u_[i], 0.0);
  }

  // One matrix-vector product for all rows (column-major A: a row-by-row dot would stride through memory).
  int most_violated() {
    Ax_.noalias() = qp_.A * x_;
    int p = -1;
    double worst = -tol_;
    for (int k = 0; k < total(); ++k) {
      if (in_active_[k] || !exists(k)) continue;
      const double s = k < m_ ? qp_.b[k] - Ax_[k] : slack(k);
      const double v = s / normal_norm(k);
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
        if (std::isfinite(t2)) x_ += t * z;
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

  const QpProblem& qp_;
  int n_, m_;
  double tol_;
  int max_iter_ = 0;
  Eigen::VectorXd row_norm_;
  Eigen::MatrixXd J_, R_;
  Eigen::VectorXd u_, x_, x0_, Ax_;
  std::vector<int> active_;
  std::vector<bool> in_active_;
  int q_ = 0;
  int iterations_ = 0;
  int blocking_ = -1;
};

}  // namespace

QpResult solve_qp(const QpProblem& qp, const QpOptions& options, const std::vector<int>* warm) {
  DualActiveSet solver(qp, options);
  return solver.run(warm);
}

KktResiduals kkt_residuals(const QpProblem& qp, const QpResult& r) {
  KktResiduals k;
  const Eigen::VectorXd grad = qp.H * r.d + qp.c + qp.A.transpose() * r.lambda - r.mu_lower + r.mu_upper;
  k.stationarity = grad.size() ? grad.cwiseAbs().maxCoeff() : 0.0;
  auto upd = [](double& v, double x) { v = std::max(v, x); };
  for (int i = 0; i < qp.A.rows(); ++i) {
    const double g = qp.A.row(i).dot(r.d) - qp.b[i];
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
