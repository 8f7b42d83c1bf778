#include "planner/solve/ipopt_feasibility.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <utility>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/sqp_nlp.hpp"

namespace knotspan {

namespace {

// The NLP as IPOPT's TNLP: one row per (knot span, row of a sample), the worst of its samples; every
// evaluation also checks every sample's row against its tolerance and keeps the first point that meets all.
class WorstPerSpan : public Ipopt::TNLP {
 public:
  WorstPerSpan(KnotspanNlp& nlp, const std::vector<double>& z0) : nlp_(nlp), z0_(z0) {
    std::map<std::pair<int, int>, int> id;  // (span, row in sample) -> aggregated row
    group_.resize(static_cast<std::size_t>(nlp.num_rows()));
    for (int i = 0; i < nlp.num_rows(); ++i) {
      int sample = 0, row = 0;
      nlp.locate(i, sample, row);
      const std::pair<int, int> key{nlp.element_of_row(i), row};
      auto it = id.find(key);
      if (it == id.end()) {
        it = id.emplace(key, static_cast<int>(cols_.size())).first;
        cols_.push_back(nlp.element_variables(key.first));
      }
      group_[static_cast<std::size_t>(i)] = it->second;
    }
  }

  bool found() const { return found_; }
  const Eigen::VectorXd& feasible() const { return feasible_; }
  const Eigen::VectorXd& last() const { return last_; }
  int evaluations() const { return evaluations_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.num_variables();
    m = static_cast<Ipopt::Index>(cols_.size());
    nnz_jac = 0;
    for (const auto& c : cols_) nnz_jac += static_cast<Ipopt::Index>(c.size());
    nnz_h = 0;  // limited-memory quasi-Newton
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m, Ipopt::Number* gl,
                       Ipopt::Number* gu) override {
    for (Ipopt::Index i = 0; i < n; ++i) {
      xl[i] = nlp_.lower()[i];
      xu[i] = nlp_.upper()[i];
    }
    for (Ipopt::Index k = 0; k < m; ++k) {
      gl[k] = -2e19;  // IPOPT's "no lower bound"
      gu[k] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = z0_[static_cast<std::size_t>(i)];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = nlp_.cost().dot(Eigen::Map<const Eigen::VectorXd>(x, n));
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* grad) override {
    for (Ipopt::Index i = 0; i < n; ++i) grad[i] = nlp_.cost()[i];
    return true;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    if (!at(x, n)) return false;
    for (Ipopt::Index k = 0; k < m; ++k) g[k] = worst_[k];
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* irow,
                  Ipopt::Index* jcol, Ipopt::Number* values) override {
    if (values == nullptr) {
      Ipopt::Index e = 0;
      for (std::size_t k = 0; k < cols_.size(); ++k)
        for (int j : cols_[k]) {
          irow[e] = static_cast<Ipopt::Index>(k);
          jcol[e] = j;
          ++e;
        }
      return true;
    }
    if (!at(x, n)) return false;
    if (!jacobian_current_) {
      // The rows asked for, ascending (the Nlp's order), and where each aggregated row's worst sample sits.
      std::vector<std::pair<int, int>> asked;  // (Nlp row, aggregated row)
      for (std::size_t k = 0; k < cols_.size(); ++k) asked.emplace_back(argmax_[k], static_cast<int>(k));
      std::sort(asked.begin(), asked.end());
      std::vector<int> rows;
      for (const auto& a : asked) rows.push_back(a.first);
      sqp::SparseRows J;
      nlp_.jacobian(rows, J);
      const Eigen::MatrixXd dense = J.to_dense();
      jacobian_.resize(static_cast<Eigen::Index>(cols_.size()), n);
      for (std::size_t r = 0; r < asked.size(); ++r)
        jacobian_.row(asked[r].second) = dense.row(static_cast<Eigen::Index>(r));
      jacobian_current_ = true;
    }
    Ipopt::Index e = 0;
    for (std::size_t k = 0; k < cols_.size(); ++k)
      for (int j : cols_[k]) values[e++] = jacobian_(static_cast<Eigen::Index>(k), j);
    return jacobian_.allFinite();
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    return !found_ && !nlp_.should_stop();  // false stops IPOPT
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    last_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 private:
  // Every sample's rows at x (once per point), their worst per aggregated row, and the feasibility test.
  bool at(const Ipopt::Number* x, Ipopt::Index n) {
    const Eigen::Map<const Eigen::VectorXd> z(x, n);
    if (have_ && z == z_) return g_.allFinite();
    z_ = z;
    have_ = true;
    jacobian_current_ = false;
    ++evaluations_;
    nlp_.values(z_, g_);
    worst_.setConstant(static_cast<Eigen::Index>(cols_.size()), -std::numeric_limits<double>::infinity());
    argmax_.assign(cols_.size(), -1);
    for (Eigen::Index i = 0; i < g_.size(); ++i) {
      const int k = group_[static_cast<std::size_t>(i)];
      if (argmax_[static_cast<std::size_t>(k)] < 0 || g_[i] > worst_[k]) {
        worst_[k] = g_[i];
        argmax_[static_cast<std::size_t>(k)] = static_cast<int>(i);
      }
    }
    if (!g_.allFinite()) return false;
    if (nlp_.should_stop()) return true;  // g_ may be cut short: nothing is found from it (IPOPT stops next)
    if (!found_ && (g_.array() <= nlp_.tolerances().array()).all()) {
      found_ = true;
      feasible_ = z_;
    }
    return true;
  }

  KnotspanNlp& nlp_;
  const std::vector<double>& z0_;
  std::vector<int> group_;                // Nlp row -> aggregated row
  std::vector<std::vector<int>> cols_;    // aggregated row -> the variables of its span (ascending)
  Eigen::VectorXd z_, g_, worst_, feasible_, last_;
  std::vector<int> argmax_;               // aggregated row -> its worst Nlp row at z_
  Eigen::MatrixXd jacobian_;              // aggregated rows x variables at z_
  bool have_ = false, jacobian_current_ = false, found_ = false;
  int evaluations_ = 0;
};

std::string ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return "IPOPT converged to a point that misses a sample's row";
    case Ipopt::Infeasible_Problem_Detected:
      return "IPOPT found the problem locally infeasible";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "IPOPT iteration limit";
    case Ipopt::Maximum_CpuTime_Exceeded:
    case Ipopt::User_Requested_Stop:
      return "time limit";
    case Ipopt::Restoration_Failed:
      return "IPOPT restoration failed";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "IPOPT search direction too small";
    default:
      return "IPOPT error " + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

FeasibilitySearch find_feasible_point(const TrajectoryProblem& problem, const SolverOptions& options,
                                      const std::vector<double>& z0, int max_iterations) {
  static std::mutex serial;  // Debian's IPOPT uses the sequential MUMPS, which is not re-entrant
  const std::lock_guard<std::mutex> lock(serial);
  const auto t0 = std::chrono::steady_clock::now();
  FeasibilitySearch out;
  KnotspanNlp nlp(problem, options);
  Ipopt::SmartPtr<WorstPerSpan> tnlp = new WorstPerSpan(nlp, z0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", max_iterations);
  // CPU seconds (IPOPT's measure): never more than the wall time to the deadline; the intermediate callback
  // stops at the deadline itself (KnotspanNlp::should_stop).
  app->Options()->SetNumericValue(
      "max_cpu_time", std::max(1e-3, std::min(1e9, stage_options(options).deadline.remaining_s())));
  app->Options()->SetNumericValue("tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
  std::istringstream no_options;  // never an ipopt.opt of the working directory
  Ipopt::ApplicationReturnStatus st = app->Initialize(no_options);
  if (st == Ipopt::Solve_Succeeded) {
    st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    if (Ipopt::IsValid(stats)) out.iterations = stats->IterationCount();
  }
  out.found = tnlp->found();
  const Eigen::VectorXd& z = out.found ? tnlp->feasible() : tnlp->last();
  out.z = z.size() == static_cast<Eigen::Index>(z0.size()) ? std::vector<double>(z.data(), z.data() + z.size())
                                                          : z0;
  out.evaluations = tnlp->evaluations();
  out.status = out.found ? "FOUND" : ipopt_status_name(st);
  out.seconds = seconds_since(t0);
  return out;
}

}  // namespace knotspan
