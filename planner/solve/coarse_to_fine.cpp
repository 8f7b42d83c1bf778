#include "planner/solve/coarse_to_fine.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <string>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/refinement.hpp"

namespace knotspan {

namespace {

// Fit points per fine span: each mutable control point has p + 1 spans of support, so 8 points a span
// over-determine it many times whatever the degree.
constexpr int kFitPointsPerSpan = 8;

std::string k_text(const TrajectoryProblem& p) { return "K = " + std::to_string(p.basis().num_control()); }

}  // namespace

int coarser_control(int num_control, int coarse) {
  if (coarse <= 0 || 4 * num_control < 5 * coarse) return 0;
  return std::max(coarse, num_control / 2);
}

std::vector<double> refit_guess(const TrajectoryProblem& fine, const SplineTrajectory& other) {
  const BSplineBasis& basis = fine.basis();
  const int K = basis.num_control(), p = basis.degree(), dof = fine.dof();
  const double T = other.duration;
  const BoundaryControl ends = boundary_control(basis, fine.start(), fine.goal(), T);
  const int n = kFitPointsPerSpan * basis.num_spans() + 1;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, fine.num_mutable()), rhs(n, dof);
  std::vector<double> b0(static_cast<std::size_t>(p + 1));
  Eigen::VectorXd q(dof);
  for (int i = 0; i < n; ++i) {
    const double u = double(i) / (n - 1);
    other.evaluate(u * T, q.data(), nullptr, nullptr);
    const int first = basis.evaluate(u, b0.data(), nullptr, nullptr);
    for (int a = 0; a <= p; ++a) {
      const int k = first + a;
      if (fine.is_mutable(k))
        A(i, k - kBoundaryControls) = b0[static_cast<std::size_t>(a)];
      else  // rows 0..2 of `ends` are c_0..c_2, rows 3..5 are c_{K-3}..c_{K-1}
        q -= b0[static_cast<std::size_t>(a)] *
             ends.value.row(k < kBoundaryControls ? k : k - K + 2 * kBoundaryControls).transpose();
    }
    rhs.row(i) = q.transpose();
  }
  const Eigen::MatrixXd X = (A.transpose() * A).ldlt().solve(A.transpose() * rhs);
  std::vector<double> z(static_cast<std::size_t>(fine.num_z()));
  for (int k : fine.mutable_controls())
    for (int j = 0; j < dof; ++j) z[static_cast<std::size_t>(fine.z_index(j, k))] = X(k - kBoundaryControls, j);
  z[static_cast<std::size_t>(fine.t_index())] = T;
  return z;
}

Plan solve_coarse_to_fine(const TrajectoryProblem& problem, const SolverOptions& options, int coarse,
                          const LevelGuess& guess) {
  const int Kc = coarser_control(problem.basis().num_control(), coarse);
  if (Kc == 0) return solve_refined(problem, options, guess(problem));
  const auto t0 = std::chrono::steady_clock::now();
  // Every solve shares the one budget: one that starts with none left stops at once with its guess judged,
  // so the plan returned is always this problem's.
  auto remaining = [&] {
    SolverOptions s = options;
    s.time_limit_s = options.time_limit_s - seconds_since(t0);
    return s;
  };
  ProblemOptions co = problem.options();
  co.num_control = Kc;
  const TrajectoryProblem level(problem.robot(), problem.scene(), problem.start(), problem.goal(), co);
  Plan c = solve_coarse_to_fine(level, options, coarse, guess);
  std::string why = "found no plan (" + c.failure_reason + ")";
  if (c.success) {
    Plan f = solve_refined(problem, remaining(), refit_guess(problem, c.trajectory));
    add_earlier_level(f.stats, c.stats);
    if (f.success) {
      f.notes.push_back("coarse to fine: solved with " + k_text(level) + " first, its plan refitted to " +
                        k_text(problem) + " as the guess");
      return f;
    }
    why = "planned, but the " + k_text(problem) + " solve from it did not (" + f.failure_reason + ")";
    c = std::move(f);
  }
  Plan d = solve_refined(problem, remaining(), guess(problem));
  add_earlier_level(d.stats, c.stats);
  d.notes.push_back("coarse to fine: " + k_text(level) + " " + why + "; solved directly");
  return d;
}

}  // namespace knotspan
