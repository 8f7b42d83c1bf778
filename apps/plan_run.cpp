#include "plan_run.hpp"

#include <cstdio>
#include <filesystem>

#include "planner/io/trajectory_io.hpp"
#include "planner/solve/planner.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::cli {

void PlanArgs::add(CLI::App& app) {
  models.add(app);
  task.add(app);
  problem.add(app);
  solver.add(app, true);
  app.add_option("--out", out_dir, "output folder (default renders/<scene>_task<N>)");
  app.add_flag("--json", json, "print the summary as JSON");
  app.add_option("--csv-rate", csv_rate_hz, "sampling rate of trajectory.csv (Hz)")->capture_default_str();
}

std::unique_ptr<PlanRun> run_plan(const PlanArgs& a,
                                  const std::function<void(const LoadedWorld&)>& check_world) {
  auto run = std::make_unique<PlanRun>();
  const PlanOptions options = a.solver.resolve();  // first: a bad option name fails before any file is read
  if (!(a.csv_rate_hz > 0.0)) throw_input_error("", "--csv-rate", "must be positive");
  run->world = load_world(a.models);
  // Hashed before planning: the record names the files as they were when the plan was made from them.
  const ModelProvenance provenance = provenance_of(run->world.robot().files, run->world.scene().file);
  run->task = resolve_task(a.task, run->world.robot());
  check_collision_free(run->world.robot(), run->world.scene(), run->task);
  if (check_world) check_world(run->world);
  run->request = PlanRequest(run->world.world, run->task.start, run->task.goal, a.problem.resolve(), options);
  run->problem = std::make_unique<TrajectoryProblem>(run->request);
  const bool custom = !a.task.start.empty();
  run->label = custom ? "custom task"
                      : "task " + std::to_string(a.task.task) + " (" + run->task.start_name + " -> " +
                            run->task.goal_name + ")";
  run->out_dir = !a.out_dir.empty() ? a.out_dir
                                    : "renders/" + run->world.scene().name +
                                          (custom ? "_custom" : "_task" + std::to_string(a.task.task));
  std::fprintf(stderr, "knotspan: planning %s with %s ...\n", run->label.c_str(), a.solver.method.c_str());
  run->plan = plan(*run->problem, run->request.plan);
  if (!run->plan.success) return run;
  std::filesystem::create_directories(run->out_dir);
  TrajectoryRecord rec{run->plan.trajectory,
                       run->world.robot().joint_names(),
                       run->task.start,
                       run->task.goal,
                       a.solver.method,
                       provenance,
                       run->label};
  const std::string json_path = run->out_dir + "/" + kTrajectoryJsonFile,
                    csv_path = run->out_dir + "/" + kTrajectoryCsvFile;
  write_trajectory_json(json_path, rec, &run->plan);
  write_trajectory_csv(csv_path, run->plan.trajectory, rec.joint_names, a.csv_rate_hz);
  run->outputs = {json_path, csv_path};
  return run;
}

}  // namespace knotspan::cli
