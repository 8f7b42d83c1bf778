#pragma once
// Planning as the commands do it: check every flag and the output folder, load, check, lock the output
// folder, plan; the trajectory files are staged only for a feasible plan and appear when the command commits.
#include <functional>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "planner/io/model_provenance.hpp"
#include "planner/io/output_folder.hpp"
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
  std::unique_ptr<OutputFolder> folder;  // locked for the whole run; nothing of it appears before commit
  ModelProvenance provenance;
  std::vector<std::string> outputs;  // committed files
};

// Throws InputError for bad input, all of it found before planning: the flags and the output folder first,
// then the files. `check_world` runs on the loaded robot and scene before planning (e.g. to build the sim
// model); it may throw InputError. Writes nothing: see stage_trajectory.
std::unique_ptr<PlanRun> run_plan(const PlanArgs& args,
                                  const std::function<void(const LoadedWorld&)>& check_world = {});

// Stages trajectory.json and trajectory.csv of a feasible plan in run.folder.
RecordedFile stage_trajectory(const PlanRun& run, const PlanArgs& args);

}  // namespace knotspan::cli
