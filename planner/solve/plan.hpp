#pragma once
// What a planning request asks for and what it returns (the types the CLI, the benchmark and tests share).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planner/gradients/constraint_function.hpp"
#include "planner/solve/feasibility.hpp"
#include "planner/solve/time_optimality.hpp"

namespace knotspan {

enum class GuessMode { kPaper, kDefault };
GuessMode parse_guess(const std::string& name);
const char* guess_name(GuessMode g);

// Which SQP solves the NLP: NLopt's SLSQP (with knotspan's restart rounds and candidate choice) or knotspan's
// own structured SQP (planner/sqp, driven by planner/solve/sqp_driver.cpp).
enum class Solver { kSlsqp, kSqp };
Solver parse_solver(const std::string& name);  // throws InputError naming the value
const char* solver_name(Solver s);

namespace sqp {
struct SqpWarmStart;
}

struct SolverOptions {
  Method method = Method::kSpdup3;
  Solver solver = Solver::kSlsqp;
  int max_evaluations = 400;   // NLopt maxeval: SQP iterations including line-search points
  double time_limit_s = 20.0;  // per solve
  double ftol_rel = 1e-6;
  double xtol_rel = 1e-6;
  double constraint_tol = 1e-9;
  double min_duration_s = 0.02;
  double max_duration_s = 120.0;
  // Bound control points by the joint limits (by the convex-hull property the whole spline then respects
  // them).
  bool bound_control_points = true;
  // With bounded control points the position rows can never be violated: SLSQP is not given them (its dense
  // QP costs grow with every row).
  bool skip_position_rows = true;
  // Set by another thread when this solve's result is no longer needed: it stops at the next evaluation.
  const std::atomic<bool>* cancel = nullptr;
  // The paper's protocol exactly: one SLSQP call with NLopt's own stopping tests, every row (position rows
  // included), no bounds on the control points, and NLopt's answer judged as it is: no restarts, re-timing,
  // candidate choice or re-solves (the lower bound on T stays, a negative duration is no trajectory).
  bool plain = false;
};

struct PlanOptions {
  SolverOptions solver;
  GuessMode guess = GuessMode::kDefault;
  std::uint64_t seed = 1;
  int restarts = 8;            // default mode: further attempts from new guesses when one fails
  int threads = 1;             // default mode: attempts run this many at a time (same result for any count)
  double time_limit_s = 60.0;  // the whole plan() call, restarts included; each attempt gets what is left
};

struct PlanStats {
  long n_eval = 0;
  double compute_s = 0.0;     // wall time of the whole plan() call
  double constraint_s = 0.0;  // computing constraint values
  double gradient_s = 0.0;    // computing Jacobians
  double solver_s = 0.0;      // everything else (SQP, guesses, verdicts)
  double qp_s = 0.0;          // of solver_s: inside the QP subproblems (sqp only; 0 for slsqp, not separable)
  int sqp_iterations = 0;     // sqp only
  int qp_iterations = 0;      // sqp only: active-set changes over all QPs
  int attempts = 0;
  int solver_rows = 0;        // rows SLSQP was given in the last round (of the function's num_rows())
  std::string solver_status;  // NLopt's last result
};

struct Plan {
  bool success = false;
  bool success_loose = false;
  SplineTrajectory trajectory;
  std::vector<double> z;
  PlanStats stats;
  FeasibilityReport check;
  std::string failure_reason;      // empty on success
  std::vector<std::string> notes;  // e.g. margins reduced because a boundary state is close to an obstacle
  // The duration-dependent row closest to the limits the plan was solved against (a re-solve after a miss
  // between samples aims at tightened ones): a time-optimal plan has one within the acceptance tolerance.
  TimingMargin timing;
  // sqp only: its quasi-Newton model and last active set, for replan() to warm-start from.
  std::shared_ptr<const sqp::SqpWarmStart> sqp_warm;
};

// failure_reason of a plan that missed the verdict: the worst constraint, where, and how the solver ended.
inline void describe_failure(Plan& plan) {
  const WorstConstraint& w = plan.check.worst;
  plan.failure_reason = "worst constraint " + w.name + (w.obstacle.empty() ? "" : " (" + w.obstacle + ")") +
                        " = " + std::to_string(w.value) + (w.is_clearance ? " m" : "") +
                        " at t = " + std::to_string(w.time_s) + " s; solver " + plan.stats.solver_status;
}

}  // namespace knotspan
