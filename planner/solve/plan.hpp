#pragma once
// What a planning request asks for and what it returns (the types the CLI, the benchmark and tests share).
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/gradients/constraint_function.hpp"
#include "planner/request/plan_options.hpp"
#include "planner/problem/duration_lower_bound.hpp"
#include "planner/solve/feasibility.hpp"
#include "planner/solve/kkt_certificate.hpp"
#include "planner/solve/plan_status.hpp"
#include "planner/solve/time_optimality.hpp"

namespace knotspan {

namespace sqp {
struct SqpWarmStart;
}

struct PlanStats {
  long n_eval = 0;
  double compute_s = 0.0;     ///< wall time of the whole plan() call
  double constraint_s = 0.0;  ///< computing constraint values
  double gradient_s = 0.0;    ///< computing Jacobians
  double solver_s = 0.0;      ///< everything else (SQP, guesses, verdicts)
  double qp_s = 0.0;          ///< of solver_s: inside the QP subproblems (sqp only; 0 for slsqp, not separable)
  int sqp_iterations = 0;     ///< sqp only
  int qp_iterations = 0;      ///< sqp only: active-set changes over all QPs
  int attempts = 0;
  int solver_rows = 0;        ///< rows SLSQP was given in the last round (of the function's num_rows()); sqp: mean rows of its QPs
  std::string solver;         ///< the solver of the last solve: "slsqp" or "sqp" (what kAuto stood for)
  std::string solver_status;  ///< its last result (NLopt's, or the sqp's named outcome)
};

struct Plan {
  bool success = false;
  bool success_loose = false;
  SplineTrajectory trajectory;
  std::vector<double> z;
  PlanStats stats;
  FeasibilityReport check;
  std::string failure_reason;      ///< empty on success
  std::vector<std::string> notes;  ///< e.g. margins reduced because a boundary state is close to an obstacle
  /// The duration-dependent row closest to the limits the plan was solved against (a re-solve after a miss
  /// between samples aims at tightened ones): a time-optimal plan has one within the acceptance tolerance.
  TimingMargin timing;
  /// sqp only: its quasi-Newton model and last active set, for replan() to warm-start from.
  std::shared_ptr<const sqp::SqpWarmStart> sqp_warm;
  /// What the plan is (plan_status.hpp), set once at the end of plan() and replan(): OPTIMAL and FEASIBLE
  /// exactly when `success`; OPTIMAL only where `kkt` holds.
  PlanStatus status = PlanStatus::kLimitViolated;
  /// The KKT certificate of a successful plan (evaluated false for the others); its wall time, kkt_check_s,
  /// is part of stats.compute_s and stats.solver_s.
  KktCertificate kkt;
  double kkt_check_s = 0.0;
  /// T_lb of the problem (any motion within the true limits takes at least that long) and T / T_lb.
  DurationBound duration_bound;
  double duration_ratio = std::numeric_limits<double>::quiet_NaN();
  /// The IPOPT restoration (--restoration ipopt) ran in this call, whether or not its point was used.
  bool restoration_used = false;
};

/// failure_reason of a plan that missed the verdict: the worst constraint, where, and how the solver ended.
inline void describe_failure(Plan& plan) {
  if (plan.check.timed_out) {
    plan.failure_reason = "time limit: the plan could not be judged at every sample in time; solver " +
                          plan.stats.solver_status;
    return;
  }
  const WorstConstraint& w = plan.check.worst;
  plan.failure_reason = "worst constraint " + w.name + (w.obstacle.empty() ? "" : " (" + w.obstacle + ")") +
                        " = " + std::to_string(w.value) + (w.is_clearance ? " m" : "") +
                        " at t = " + std::to_string(w.time_s) + " s; solver " + plan.stats.solver_status;
}

}  // namespace knotspan
