#pragma once
// Planning as the commands do it: parse, load, check, plan, and write trajectory files only for a feasible
// plan.
#include <functional>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "planner/problem/trajectory_problem.hpp"
#include "planner/solve/plan.hpp"

namespace knotspan::cli {

struct PlanArgs {
  ModelArgs models;
  TaskArgs task;
  ProblemArgs problem;
  SolverArgs solver;
  std::string out_dir;  // default renders/<scene>_task<N>
  bool json = false;
  double csv_rate_hz = 1000.0;
  void add(CLI::App& app);
};

struct PlanRun {
  LoadedWorld world;
  Task task;
  PlanRequest request;                         // on world.world: what was planned, exactly
  std::unique_ptr<TrajectoryProblem> problem;  // built from request
  Plan plan;
  std::string out_dir, label;
  std::vector<std::string> outputs;
};

// Throws InputError for bad input. Never writes anything unless the plan is feasible. `check_world` runs
// on the loaded robot and scene before planning (e.g. to build the sim model); it may throw InputError.
std::unique_ptr<PlanRun> run_plan(const PlanArgs& args,
                                  const std::function<void(const LoadedWorld&)>& check_world = {});

}  // namespace knotspan::cli
