// `knotspan plan` (plan only) and `knotspan plan-and-verify` (plan, verify in MuJoCo, render).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_sets.hpp"
#include "plan_run.hpp"
#include "planner/io/trajectory_io.hpp"
#include "report.hpp"
#include "sim_bridge.hpp"

namespace knotspan::cli {

namespace {

int report_plan(const PlanRun& run, const PlanArgs& a, const char* command, const SimOutcome* sim) {
  RunReport r;
  r.command = command;
  r.task_label = run.label;
  r.method = a.solver.method;
  r.plan = &run.plan;
  r.world = &run.world;
  r.outputs = run.outputs;
  r.out_dir = run.out_dir;
  if (sim) {
    r.verification = sim->summary;
    r.verification_summary = sim->headline;
    r.outputs.insert(r.outputs.end(), sim->outputs.begin(), sim->outputs.end());
  }
  if (a.json)
    print_json(r);
  else
    print_human(r);
  if (!run.plan.success) return kNoFeasiblePlan;
  if (sim && !sim->passed) return kFailedVerification;
  return kOk;
}

}  // namespace

void add_plan_commands(CLI::App& root, int& exit_code) {
  auto* plan = root.add_subcommand("plan", "plan a time-optimal trajectory (no simulation)");
  auto pa = std::make_shared<PlanArgs>();
  pa->add(*plan);
  plan->callback([pa, &exit_code] {
    auto run = run_plan(*pa);
    if (run->plan.success) {
      stage_trajectory(*run, *pa);
      run->outputs = run->folder->commit(files_of_the_older_trajectory(run->out_dir));
    }
    exit_code = report_plan(*run, *pa, "plan", nullptr);
  });

  auto* pv = root.add_subcommand(
      "plan-and-verify",
      "plan, execute in MuJoCo with torque control, verify between samples, render a video");
  auto pva = std::make_shared<PlanArgs>();
  auto sim = std::make_shared<SimArgs>();
  pva->add(*pv);
  sim->add(*pv);
  pv->callback([pva, sim, &exit_code] {
    sim->check(false, true, true);  // bad verifier, sim and video flags fail before planning
    // The sim model is built before anything is written: a robot MuJoCo cannot take is bad input, and
    // must not leave trajectory files behind.
    std::unique_ptr<SimModel> model;
    auto run = run_plan(*pva, [&](const LoadedWorld& w) {
      model = std::make_unique<SimModel>(build_sim_model(w.world, *sim));
    });
    if (!run->plan.success) {
      exit_code = report_plan(*run, *pva, "plan-and-verify", nullptr);
      return;
    }
    const RecordedFile judged = stage_trajectory(*run, *pva);
    RunFacts facts;
    facts.title = run->world.scene().name + " " + run->label;
    facts.robot = robot_files_text(run->world.robot()) + " (" + origin_text(run->world) + ")";
    facts.payload = payload_text(run->world.robot().payload);
    facts.scene = run->world.scene().file + " (" + run->world.scene_origin + ")";
    facts.method = pva->solver.method;
    facts.solver = run->plan.stats.solver;
    facts.status = run->plan.stats.solver_status;
    facts.duration_s = run->plan.trajectory.duration;
    facts.compute_s = run->plan.stats.compute_s;
    SimOutcome outcome = verify_and_render(*model, run->plan.trajectory, judged, *run->folder, *sim, facts);
    run->folder->commit(files_of_the_older_trajectory(run->out_dir));
    run->outputs = {run->folder->path(kTrajectoryJsonFile), run->folder->path(kTrajectoryCsvFile)};
    exit_code = report_plan(*run, *pva, "plan-and-verify", &outcome);
  });
}

}  // namespace knotspan::cli
