#include "planner/solve/call_end.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "planner/solve/solver_bounds.hpp"

namespace knotspan {

void say_how_the_call_ended(Plan& p, const PlanOptions& o) {
  if (o.solver.cancel && o.solver.cancel->load()) {
    p.notes.push_back("cancelled: the stages still at work were stopped");
    if (!p.success && p.failure_reason.rfind("cancelled", 0) != 0)
      p.failure_reason = "cancelled; " + p.failure_reason;
    return;
  }
  if (!o.solver.deadline.time_up()) return;
  char limit[48];
  std::snprintf(limit, sizeof limit, "%g s", o.time_limit_s);
  p.notes.push_back(
      std::string("time limit: the call's deadline (") + limit +
      ") passed and stopped the stages still at work" +
      (p.success ? "; this plan passed the verdict, but a shorter one may have been found in more time"
                 : ""));
  if (!p.success && p.failure_reason.rfind("time limit", 0) != 0)
    p.failure_reason = std::string("time limit (") + limit + ") reached; " + p.failure_reason;
}

namespace {
// Below this the certificate of a fast plan would be cut by timer noise rather than by its cost.
constexpr double kMinCertificateTime_s = 0.5;
}  // namespace

PlanStatus failure_status(const Plan& p, const PlanOptions& o) {
  if (o.solver.cancel && o.solver.cancel->load()) return PlanStatus::kCancelled;
  if (p.check.timed_out || o.solver.deadline.time_up()) return PlanStatus::kTimeLimit;
  if (!p.check.finite || p.stats.solver_status == "NON_FINITE" || p.failure_reason.rfind("non-finite", 0) == 0)
    return PlanStatus::kNonFinite;
  return PlanStatus::kLimitViolated;
}

void state_the_plan(Plan& p, const TrajectoryProblem& problem, const PlanOptions& o) {
  p.duration_bound = duration_lower_bound(problem);
  p.duration_ratio = p.duration_bound.lower_s > 0.0 ? p.trajectory.duration / p.duration_bound.lower_s
                                                    : std::numeric_limits<double>::quiet_NaN();
  p.kkt = KktCertificate{};
  p.kkt_check_s = 0.0;
  if (!p.success || static_cast<int>(p.z.size()) != problem.num_z()) {
    p.status = p.success ? PlanStatus::kFeasible : failure_status(p, o);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  // The box the solver had: SLSQP drops the control-point bounds in the plain protocol, the sqp keeps them.
  const bool bounded = o.solver.bound_control_points && !(o.solver.plain && p.stats.solver == "slsqp");
  const SolverBounds b = solver_bounds(problem, o.solver, bounded);
  // The check may take as long as the plan took (at least kMinCertificateTime_s), never past the call's
  // deadline: a caller's time limit bounds the whole call, and a plan is not held back for its certificate.
  const Deadline deadline =
      o.solver.deadline.earlier(Deadline::after(std::max(kMinCertificateTime_s, p.stats.compute_s)));
  p.kkt = kkt_certificate(problem, p.z, b.lower, b.upper, kCertificateTolerances, deadline);
  p.kkt_check_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The call's wall time holds the certificate too: the caller waited for it.
  p.stats.compute_s += p.kkt_check_s;
  p.stats.solver_s += p.kkt_check_s;
  p.status = p.kkt.holds ? PlanStatus::kOptimal : PlanStatus::kFeasible;
  if (!p.kkt.evaluated) p.notes.push_back("KKT certificate not checked: " + p.kkt.not_checked + "; the plan is FEASIBLE");
}

}  // namespace knotspan
