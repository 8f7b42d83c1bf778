#include "planner/solve/coarse_to_fine.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <string>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/refinement.hpp"
#include "planner/solve/time_optimality.hpp"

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

namespace {

// This problem's plan when the deadline (or a cancellation) ended the call at a coarser level: a coarse plan
// that passed, refitted, judged while the deadline's grace lasts (it often passes at this level too); else
// the straight line, not judged. Either way the plan returned is this problem's, and says what happened.
Plan unsolved(const TrajectoryProblem& problem, const SolverOptions& options, const TrajectoryProblem& level,
              const Plan& coarse, const std::string& why) {
  Plan p;
  p.stats = coarse.stats;
  p.notes = problem.notes();
  if (coarse.success) {
    p.z = refit_guess(problem, coarse.trajectory);
    p.trajectory = problem.trajectory(p.z.data());
    p.check = check_feasibility(problem, p.trajectory, options.deadline);
  } else {
    p.z = straight_line_guess(problem, duration_estimate(problem));
    p.trajectory = problem.trajectory(p.z.data());
    p.check.timed_out = true;
    p.check.worst.name = "time limit (not judged)";
  }
  p.success = p.check.success;
  p.success_loose = p.check.success_loose;
  if (p.success)
    p.timing = timing_margin(problem, p.z.data());
  else
    describe_failure(p);
  p.notes.push_back("coarse to fine: " + k_text(level) + " " +
                    (coarse.success
                         ? "planned, and the call's time ran out: its plan refitted to " + k_text(problem) +
                               (p.success ? " passed the verdict as it is" : " was not solved further")
                         : why + ", and the call's time ran out before " + k_text(problem) + " was solved"));
  return p;
}

}  // namespace

Plan solve_coarse_to_fine(const TrajectoryProblem& problem, const SolverOptions& given, int coarse,
                          const LevelGuess& guess) {
  const SolverOptions options = stage_options(given);
  const int Kc = coarser_control(problem.basis().num_control(), coarse);
  if (Kc == 0) return solve_refined(problem, options, guess(problem));
  // Every solve shares the one deadline: one that starts after it stops at once with its guess judged (in
  // the deadline's grace), so the plan returned is always this problem's.
  ProblemOptions co = problem.options();
  co.num_control = Kc;
  const TrajectoryProblem level(problem.robot(), problem.scene(), problem.start(), problem.goal(), co);
  Plan c = solve_coarse_to_fine(level, options, coarse, guess);
  std::string why = "found no plan (" + c.failure_reason + ")";
  if (must_stop(options)) return unsolved(problem, options, level, c, why);
  if (c.success) {
    Plan f = solve_refined(problem, options, refit_guess(problem, c.trajectory));
    add_earlier_level(f.stats, c.stats);
    if (f.success) {
      f.notes.push_back("coarse to fine: solved with " + k_text(level) + " first, its plan refitted to " +
                        k_text(problem) + " as the guess");
      return f;
    }
    why = "planned, but the " + k_text(problem) + " solve from it did not (" + f.failure_reason + ")";
    if (must_stop(options)) {  // a direct solve would stop at once: this is the plan
      f.notes.push_back("coarse to fine: " + k_text(level) + " " + why);
      return f;
    }
    c = std::move(f);
  }
  Plan d = solve_refined(problem, options, guess(problem));
  add_earlier_level(d.stats, c.stats);
  d.notes.push_back("coarse to fine: " + k_text(level) + " " + why + "; solved directly");
  return d;
}

}  // namespace knotspan
