#include "planner/solve/call_end.hpp"

#include <cstdio>
#include <string>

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

}  // namespace knotspan
