#include "plan_run.hpp"

#include <cstdio>
#include <filesystem>

#include "planner/io/trajectory_io.hpp"
#include "planner/solve/planner.hpp"
#include "planner/util/content_hash.hpp"
#include "planner/util/errors.hpp"

namespace knotspan::cli {

void PlanArgs::add(CLI::App& app) {
  models.add(app);
  task.add(app);
  problem.add(app);
  solver.add(app, true);
  app.add_option("--out", out_dir, "output folder (default renders/<scene>_task<N>)");
  app.add_flag("--json", json, "print the summary as JSON");
  app.add_option("--csv-rate", csv_rate_hz, "sampling rate of trajectory.csv (Hz), at most 10000")
      ->capture_default_str();
}

std::unique_ptr<PlanRun> run_plan(const PlanArgs& a,
                                  const std::function<void(const LoadedWorld&)>& check_world) {
  auto run = std::make_unique<PlanRun>();
  // Every flag and the output folder first: a bad one fails before any file is read.
  const PlanOptions options = a.solver.resolve();
  const ProblemOptions problem_options = a.problem.resolve();
  check_csv_rate(a.csv_rate_hz, "--csv-rate");
  check_output_folder(a.out_dir.empty() ? "renders" : a.out_dir, "--out");
  run->world = load_world(a.models);
  // Hashed before planning: the record names the files as they were when the plan was made from them.
  run->provenance = provenance_of(run->world.robot().files, run->world.scene().file);
  run->task = resolve_task(a.task, run->world.robot());
  check_collision_free(run->world.robot(), run->world.scene(), run->task);
  if (check_world) check_world(run->world);
  run->request = PlanRequest(run->world.world, run->task.start, run->task.goal, problem_options, options);
  run->problem = std::make_unique<TrajectoryProblem>(run->request);
  const bool custom = !a.task.start.empty();
  run->label = custom ? "custom task"
                      : "task " + std::to_string(a.task.task) + " (" + run->task.start_name + " -> " +
                            run->task.goal_name + ")";
  run->out_dir = !a.out_dir.empty() ? a.out_dir
                                    : "renders/" + run->world.scene().name +
                                          (custom ? "_custom" : "_task" + std::to_string(a.task.task));
  // Locked before planning, so that a second run into this folder is refused at once, not after its plan.
  run->folder = std::make_unique<OutputFolder>(run->out_dir, "--out");
  std::fprintf(stderr, "knotspan: planning %s with %s ...\n", run->label.c_str(), a.solver.method.c_str());
  run->plan = plan(*run->problem, run->request.plan);
  return run;
}

RecordedFile stage_trajectory(const PlanRun& run, const PlanArgs& a) {
  TrajectoryRecord rec;
  rec.trajectory = run.plan.trajectory;
  rec.joint_names = run.world.robot().joint_names();
  rec.start = run.task.start;
  rec.goal = run.task.goal;
  rec.method = a.solver.method;
  rec.models = run.provenance;
  rec.task_name = run.label;
  rec.payload = run.world.robot().payload;
  rec.robust = run.request.problem.robust;
  const std::string json = trajectory_json_text(rec, &run.plan);
  run.folder->stage(kTrajectoryJsonFile).write(json);
  run.folder->stage(kTrajectoryCsvFile)
      .write(trajectory_csv_text(run.plan.trajectory, rec.joint_names, a.csv_rate_hz));
  return {std::filesystem::absolute(run.folder->path(kTrajectoryJsonFile)).lexically_normal().string(),
          content_hash(json)};
}

}  // namespace knotspan::cli
