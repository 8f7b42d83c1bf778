#include "planner/problem/trajectory_problem.hpp"
#include "planner/solve/planner.hpp"

namespace knotspan {

Plan plan(const PlanRequest& request) {
  const TrajectoryProblem problem(request);
  return plan(problem, request.plan);
}

}  // namespace knotspan
