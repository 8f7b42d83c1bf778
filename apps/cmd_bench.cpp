// `knotspan bench`: the paper's Table I / Fig. 4 benchmark (and, with --micro, the cost of the building
// blocks).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>

#include "bench_csv.hpp"
#include "bench_outputs.hpp"
#include "bench_qp.hpp"
#include "bench_replan.hpp"
#include "bench_runner.hpp"
#include "bench_shard.hpp"
#include "bench_page.hpp"
#include "bench_summary.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "planner/gradients/constraint_function.hpp"
#include "planner/io/output_folder.hpp"
#include "planner/robot/dynamics.hpp"
#include "planner/solve/dense_work.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/planner.hpp"
#include "planner/util/errors.hpp"
#include "planner/world/coherent_broad_phase.hpp"
#include "sim/piped_program.hpp"
#include "sim/verifier.hpp"

namespace knotspan::cli {

namespace {

// Whether two folder names are one folder (a folder not created yet is compared by its absolute name).
bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ec;
  const std::string x = a.empty() ? "." : a, y = b.empty() ? "." : b;
  const bool same = std::filesystem::equivalent(x, y, ec);
  return ec ? std::filesystem::weakly_canonical(x, ec) == std::filesystem::weakly_canonical(y, ec) : same;
}

// Median over batches of the per-call time (ns) of fn.
template <typename F>
double median_ns(int calls_per_batch, F fn) {
  std::vector<double> t;
  for (int b = 0; b < 21; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < calls_per_batch; ++i) fn(i);
    t.push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
                calls_per_batch);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void micro_benchmark(const LoadedWorld& w, const TaskSet& tasks, const ProblemOptions& po) {
  const RobotModel& r = w.robot();
  std::mt19937 rng(1);
  std::vector<JointVector> qs;
  for (int i = 0; i < 256; ++i) {
    JointVector q(r.dof());
    for (int j = 0; j < r.dof(); ++j)
      q[j] = std::uniform_real_distribution<double>(r.bodies[j].limits.lower, r.bodies[j].limits.upper)(rng);
    qs.push_back(q);
  }
  volatile double sink = 0;
  FrameState fs;
  const double fk = median_ns(20000, [&](int i) {
    forward_kinematics(r, qs[i & 255].data(), fs);
    sink = sink + fs.p[r.dof() - 1].x();  // the last body: any robot has one
  });
  JointVector tau(r.dof());
  const double rn = median_ns(20000, [&](int i) {
    rnea(r, qs[i & 255].data(), qs[(i + 1) & 255].data(), qs[(i + 2) & 255].data(), tau.data());
    sink = sink + tau[0];
  });
  std::vector<FrameState> frames(256);
  for (int i = 0; i < 256; ++i) forward_kinematics(r, qs[i].data(), frames[i]);
  const double dist = median_ns(5000, [&](int i) {
    ShapeArray shapes;
    world_shapes(r, frames[i & 255], shapes);
    double d = self_distance(r, shapes).distance;
    for (int e : r.external_shapes) d = std::min(d, nearest_obstacle(shapes[e], w.scene()).distance);
    sink = sink + d;
  });
  std::printf("micro-benchmark (median of 21 batches, one thread), %s\n", machine_description().c_str());
  std::printf("  forward kinematics (%d joints)               %8.1f ns\n", r.dof(), fk);
  std::printf("  RNEA inverse dynamics                        %8.1f ns\n", rn);
  std::printf("  robot vs scene distances (%zu shapes x %zu obstacles + %zu self pairs) %8.1f ns\n",
              r.external_shapes.size(), w.scene().obstacles.size(), r.self_pairs.size(), dist);
  const Task& t = tasks.tasks[0];
  TrajectoryProblem p(w.world, t.start, t.goal, po);
  std::mt19937_64 g(3);
  std::vector<double> z = perturbed_guess(p, straight_line_guess(p, duration_estimate(p)), 0.2, g);
  Evaluation ev;
  const double full = median_ns(200, [&](int) { evaluate(p, p.solver_limits(), z.data(), ev); });
  std::printf("  one full constraint evaluation (%d samples x %d rows) %8.1f us\n", p.num_samples(),
              p.rows_per_sample(), full / 1e3);
  // Its split, part by part over the same samples (each part timed alone, in the evaluation's order).
  const int ns = p.num_samples();
  std::vector<SampleValues> vals(ns);
  const double t_fk = median_ns(200, [&](int) {
    for (int i = 0; i < ns; ++i) forward_kinematics(r, ev.states[i].q.data(), vals[i].fs);
  });
  const double t_rnea = median_ns(200, [&](int) {
    for (int i = 0; i < ns; ++i)
      rnea(r, vals[i].fs, ev.states[i].qd.data(), ev.states[i].qdd.data(), vals[i].tau.data());
  });
  const double t_tcp = median_ns(200, [&](int) {
    for (int i = 0; i < ns; ++i)
      vals[i].tcp_speed = tcp_velocity(r, vals[i].fs, ev.states[i].qd.data()).norm();
  });
  const double t_self = median_ns(200, [&](int) {
    for (int i = 0; i < ns; ++i) {
      world_shapes(r, vals[i].fs, vals[i].shapes);
      vals[i].self = self_distance(r, vals[i].shapes);
    }
  });
  CoherentBroadPhase broad;
  const double t_obst = median_ns(200, [&](int) {
    broad.reset(static_cast<int>(r.external_shapes.size()), static_cast<int>(w.scene().obstacles.size()));
    for (int i = 0; i < ns; ++i)
      for (std::size_t e = 0; e < r.external_shapes.size(); ++e)
        vals[i].external[e] = broad.nearest(static_cast<int>(e), vals[i].shapes[r.external_shapes[e]],
                                            w.scene(), DistanceBackend::kFast);
  });
  std::printf(
      "    split: FK %.1f us, RNEA %.1f us, TCP speed %.1f us, shapes + self pairs %.1f us, nearest "
      "obstacles %.1f us, spline and rows %.1f us\n",
      t_fk / 1e3, t_rnea / 1e3, t_tcp / 1e3, t_self / 1e3, t_obst / 1e3,
      std::max(0.0, full - t_fk - t_rnea - t_tcp - t_self - t_obst) / 1e3);
  for (Method m : all_methods()) {
    auto fn = make_constraint_function(m, p, p.solver_limits());
    std::vector<double> values(fn->num_rows()), jac(static_cast<std::size_t>(fn->num_rows()) * p.num_z());
    const int calls = m == Method::kBaseline || m == Method::kSpdup1 ? 5 : 50;
    const double tj = median_ns(calls, [&](int) { fn->evaluate(z.data(), values.data(), jac.data()); });
    std::printf("  %-8s values + Jacobian (%5d x %d)       %8.3f ms\n", method_name(m), fn->num_rows(),
                p.num_z(), tj / 1e6);
  }
  // The in-process verification path (benchmark, library callers): no files, no plot. Task 27 is a 2.4 s
  // plan, near the longest of the kitchen.
  const SimModel sim = SimModel::build(w.world);
  for (int index : {0, 27}) {
    if (index >= static_cast<int>(tasks.tasks.size())) continue;
    const Task& task = tasks.tasks[index];
    TrajectoryProblem problem(w.world, task.start, task.goal, po);
    const Plan planned = plan(problem, PlanOptions{});
    if (!planned.success) continue;
    bool passed = true;
    // Wall time, and this thread's CPU time, which other processes on a shared machine do not inflate.
    std::vector<double> ms, cpu_ms;
    auto cpu_now = [] {
      timespec ts;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
    };
    for (int run = 0; run < 5; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = cpu_now();
      VerifyOptions vo;
      vo.keep_series = false;
      passed = verify(sim, planned.trajectory, ExecutionOptions{}, vo).passed && passed;
      cpu_ms.push_back(cpu_now() - c0);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu_ms.begin(), cpu_ms.end());
    std::printf(
        "  verify() of task %d (T = %.3f s, in-process, no files), median of 5: %.1f ms wall, %.1f ms CPU "
        "(%s)\n",
        index, planned.trajectory.duration, ms[2], cpu_ms[2], passed ? "passed" : "FAILED");
  }
}

}  // namespace

void add_bench_command(CLI::App& root, int& exit_code) {
  auto* cmd = root.add_subcommand("bench",
                                  "benchmark the gradient strategies on the kitchen tasks (Table I, Fig. 4)");
  struct Args {
    ModelArgs models;
    std::string tasks_file = default_path("scenes/kitchen_tasks.yaml");
    std::string methods = "baseline,spdup1,spdup2,spdup3", tasks = "all", guess = "paper",
                out = "renders/bench", solvers = "auto";
    int runs = 3, threads = 1;
    std::string seed = "1";  // parse_seed
    ProblemArgs problem;
    SolverArgs solver;
    bool micro = false, verify = false;
    std::string from_csv, shard;
    std::vector<std::string> merge;
    double replan_offset = 0.0;
  };
  auto a = std::make_shared<Args>();
  a->models.add(*cmd);
  a->problem.add(*cmd);
  cmd->add_option("--tasks-file", a->tasks_file, "task YAML")->capture_default_str();
  cmd->add_option("--methods", a->methods, "comma-separated strategies")->capture_default_str();
  cmd->add_option("--solver", a->solvers,
                  "slsqp, sqp, or both comma-separated (run back to back on the same tasks and seeds); auto: sqp "
                  "with --guess default, slsqp with --guess paper")
      ->capture_default_str();
  cmd->add_option("--tasks", a->tasks, "task indices, e.g. 0,5,9-12, or all (every task of the file)")
      ->capture_default_str();
  cmd->add_option("--runs", a->runs, "runs per task (random guesses)")->capture_default_str();
  cmd->add_option("--seed", a->seed, "seed of the guesses, in [0, 2^64 - 1]")->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads")->capture_default_str();
  cmd->add_option("--guess", a->guess, "paper (random guesses as in the paper) or default")
      ->capture_default_str();
  cmd->add_option("--out", a->out,
                  std::string("output folder for ") + bench_files::kRuns + ", " + bench_files::kSummary +
                      ", " + bench_files::kReportPage + ", " + bench_files::kComputeTimePlot)
      ->capture_default_str();
  cmd->add_option("--attempt-threads", a->solver.options.threads,
                  "default guess: attempts of one run in parallel (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--restarts", a->solver.options.restarts, "default guess: restarts per run")
      ->capture_default_str();
  cmd->add_option("--coarse-control", a->solver.options.coarse_control, kCoarseControlHelp)
      ->capture_default_str();
  cmd->add_option("--max-evaluations", a->solver.options.solver.max_evaluations, "SLSQP evaluation cap")
      ->capture_default_str();
  cmd->add_option("--time-limit", a->solver.options.time_limit_s,
                  "time limit of the whole plan, restarts included (s)")
      ->capture_default_str();
  cmd->add_option("--restoration", a->solver.restoration, kRestorationHelp)->capture_default_str();
  cmd->add_flag("--plain", a->solver.options.solver.plain,
                "with --guess paper: one plain SLSQP call per run, as the paper ran it (no knotspan driver)");
  cmd->add_option(
      "--from-csv", a->from_csv,
      std::string("re-summarise and re-plot an earlier ") + bench_files::kRuns + " instead of running");
  cmd->add_option(
      "--shard", a->shard,
      "I/N: run only the (task, run) pairs whose position in the full run is I mod N, with the full "
      "run's seeds (job arrays; merge the output folders with --merge)");
  cmd->add_option("--merge", a->merge,
                  "output folders of the shards of this same configuration: merge them into --out instead of "
                  "running")
      ->expected(1, -1);
  cmd->add_flag(
      "--verify", a->verify,
      std::string("execute every successful plan in MuJoCo (writes ") + bench_files::kVerified + ")");
  cmd->add_option(
      "--replan", a->replan_offset,
      std::string(
          "warm-start benchmark instead: re-plan each task to a goal moved by up to this many rad per "
          "joint, cold and warm (first method only; writes ") +
          bench_files::kReplanRuns + ", " + bench_files::kReplanSummary + ")");
  cmd->add_flag("--micro", a->micro,
                "only time FK, RNEA, distances, one evaluation and one Jacobian per method");
  cmd->callback([a, &exit_code] {
    // The flags and the output folder first, before any file is read.
    const std::uint64_t seed = parse_seed(a->seed, "--seed");
    const ProblemOptions problem = a->problem.resolve();
    if (!a->micro) {
      check_output_folder(a->out, "--out");
      for (const std::string& dir : a->merge)
        if (same_folder(dir, a->out))
          throw_input_error(dir, "--out",
                            "is one of the shard folders given to --merge, whose files the merge would "
                            "overwrite while it reads them; merge into another folder");
    }
    LoadedWorld w = load_world(a->models);
    TaskSet tasks = TaskSet::load(a->tasks_file, w.robot());
    if (a->micro) {
      micro_benchmark(w, tasks, problem);
      micro_qp_benchmark(w, tasks, problem);
      exit_code = kOk;
      return;
    }
    BenchConfig c;
    std::stringstream ss(a->methods);
    for (std::string m; std::getline(ss, m, ',');) c.methods.push_back(method_name(parse_method(m)));
    c.guess = parse_guess(a->guess);
    c.solvers.clear();
    std::stringstream sv(a->solvers);
    for (std::string s; std::getline(sv, s, ',');)
      c.solvers.push_back(solver_name(resolved_solver(parse_solver(s), c.guess)));
    if (c.solvers.empty()) throw_input_error("", "--solver", "names no solver");
    const int n_tasks = static_cast<int>(tasks.tasks.size());
    c.tasks = parse_index_list(a->tasks == "all" ? "0-" + std::to_string(n_tasks - 1) : a->tasks, n_tasks,
                               "--tasks");
    c.runs = a->runs;
    c.seed = seed;
    c.threads = a->threads;
    check_bench_config(c);
    check_plan_options(a->solver.options, kPlanFlagNames);
    if (a->solver.options.solver.plain && c.guess != GuessMode::kPaper)
      throw_input_error("", "--plain", "only with --guess paper (the paper's protocol)");
    c.problem = problem;
    c.plan = a->solver.options;
    for (const std::string& s : c.solvers)  // an explicit ipopt must act for every solver of the run
      c.plan.restoration = parse_restoration_flag(a->solver.restoration, parse_solver(s), c.guess,
                                                  c.plan.solver.plain);
    c.plan.solver.solver = parse_solver(c.solvers.front());  // --replan uses the first
    c.verify = a->verify;
    {  // every solver and method of the run within the dense-work bounds, before any plan
      const TrajectoryProblem probe(w.world, tasks.tasks[c.tasks[0]].start, tasks.tasks[c.tasks[0]].goal,
                                    c.problem);
      for (const std::string& s : c.solvers)
        for (const std::string& m : c.methods) {
          SolverOptions so = c.plan.solver;
          so.solver = parse_solver(s);
          so.method = parse_method(m);
          check_dense_work(probe, so);
        }
    }
    if (a->replan_offset < 0.0) throw_input_error("", "--replan", "must be positive");
    if (!a->merge.empty() + !a->from_csv.empty() + !a->shard.empty() > 1)
      throw_input_error("", a->merge.empty() ? "--shard" : "--merge",
                        "--shard, --merge and --from-csv exclude one another");
    const Shard shard = a->shard.empty() ? Shard{} : parse_shard(a->shard, "--shard");
    if (a->replan_offset > 0.0 && (!a->merge.empty() || !a->shard.empty()))
      throw_input_error("", "--replan", "has no --shard or --merge");
    // Locked before the runs: a second bench into this folder is refused at once, not hours later.
    OutputFolder folder(a->out, "--out");
    if (a->replan_offset > 0.0) {
      std::vector<ReplanRow> rows = run_replan_benchmark(w, tasks, c, a->replan_offset);
      const std::string md = replan_markdown(rows, c, a->replan_offset);
      folder.stage(bench_files::kReplanRuns).write(replan_csv_text(rows));
      folder.stage(bench_files::kReplanSummary).write(md);
      const std::vector<std::string> written = folder.commit();
      std::printf("%s\nwrote %s, %s\n", md.c_str(), written[0].c_str(), written[1].c_str());
      exit_code = kOk;
      return;
    }
    TrajectoryProblem check(w.world, tasks.tasks[c.tasks[0]].start, tasks.tasks[c.tasks[0]].goal, c.problem);
    const nlohmann::json configuration = bench_configuration(c, w, a->tasks_file);
    std::vector<BenchRow> rows = !a->merge.empty()      ? merge_shards(a->merge, configuration, c)
                                 : !a->from_csv.empty() ? read_runs_csv(a->from_csv)
                                                        : run_benchmark(w, tasks, c, shard);
    for (BenchRow& r : rows)
      if (r.rows == 0) r.rows = num_constraint_rows(parse_method(r.method), check);
    folder.stage(bench_files::kRuns).write(runs_csv_text(rows));
    if (c.verify) folder.stage(bench_files::kVerified).write(verified_csv_text(rows));
    // A re-summarised CSV is not known to come from this configuration: no record for it, and an older record
    // in the folder goes, unless the CSV is the folder's own runs.csv, which it still describes.
    if (a->from_csv.empty()) folder.stage(bench_files::kConfiguration).write(bench_configuration_text(configuration, shard));
    const bool own_runs = !a->from_csv.empty() && same_folder(std::filesystem::path(a->from_csv).parent_path().string(), a->out) &&
                          std::filesystem::path(a->from_csv).filename() == bench_files::kRuns;
    std::string md = summary_markdown(rows, c, w);
    if (shard.count > 1)
      md += "\nShard " + a->shard + ": " + std::to_string(rows.size()) +
            " runs of the configuration; `bench --merge` joins the shards.\n";
    folder.stage(bench_files::kSummary).write(md);
    folder.stage(bench_files::kReportPage).write(bench_page_text(rows, c, w));
    // The plot is optional where gnuplot is not installed (said below); once drawn, its failure counts.
    const bool plotted = program_on_path("gnuplot");
    if (plotted) plot_compute_time(folder.stage(bench_files::kComputeTimePlot), rows, c);
    // Every older file of the folder goes that this run does not rewrite: it would describe other rows.
    std::vector<std::string> replaces = {bench_files::kVerified, bench_files::kComputeTimePlot};
    if (!own_runs) replaces.push_back(bench_files::kConfiguration);
    folder.commit(replaces);
    std::printf("%s\n", md.c_str());
    std::printf("wrote %s, %s, %s%s\n", folder.path(bench_files::kRuns).c_str(),
                folder.path(bench_files::kSummary).c_str(), folder.path(bench_files::kReportPage).c_str(),
                plotted ? (", " + folder.path(bench_files::kComputeTimePlot)).c_str()
                        : " (no plot: gnuplot not found on PATH; install gnuplot-nox)");
    exit_code = kOk;
  });
}

}  // namespace knotspan::cli
