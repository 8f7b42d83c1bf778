#pragma once
// One planning request: where (a World: robot + scene), from and to which states, the problem's definition
// and how to plan — everything plan() needs, in one value that the CLI, the benchmark, the Python module and
// the tests all build (in the spirit of Ruckig's InputParameter). The World is referenced, not owned: it must
// outlive the request and every problem built from it.
#include <utility>

#include "planner/request/boundary_state.hpp"
#include "planner/request/plan_options.hpp"
#include "planner/request/problem_options.hpp"
#include "planner/world/world.hpp"

namespace knotspan {

struct PlanRequest {
  const World* world = nullptr;
  BoundaryState start, goal;
  ProblemOptions problem;  ///< spline, samples, margins, distance backend
  PlanOptions plan;        ///< method, solver, guess, seed, restarts, budgets

  PlanRequest() = default;
  PlanRequest(const World& w, BoundaryState from, BoundaryState to, ProblemOptions p = {}, PlanOptions o = {})
      : world(&w), start(std::move(from)), goal(std::move(to)), problem(p), plan(o) {}
};

}  // namespace knotspan
