#include "planner/problem/trajectory_problem.hpp"
#include "planner/solve/planner.hpp"

namespace knotspan {

Plan plan(const PlanRequest& request) {
  // The deadline runs from here: building the problem is part of the call.
  PlanOptions options = request.plan;
  options.solver.deadline = request.plan.solver.deadline.earlier(Deadline::after(request.plan.time_limit_s))
                                .cancelled_by(request.plan.solver.cancel);
  const TrajectoryProblem problem(request);
  return plan(problem, options);
}

}  // namespace knotspan
