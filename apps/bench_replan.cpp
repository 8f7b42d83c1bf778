#include "bench_replan.hpp"

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>

#include "bench_runner.hpp"
#include "bench_summary.hpp"
#include "planner/io/trajectory_io.hpp"
#include "planner/solve/path_search.hpp"
#include "planner/solve/planner.hpp"

namespace knotspan::cli {

std::vector<ReplanRow> run_replan_benchmark(const LoadedWorld& world, const TaskSet& tasks,
                                            const BenchConfig& c, double offset_rad) {
  std::vector<ReplanRow> rows;
  PlanOptions options = c.plan;
  options.guess = GuessMode::kDefault;
  options.solver.method = parse_method(c.methods.front());
  const int total = static_cast<int>(c.tasks.size()) * c.runs;
  int done = 0;
  for (int task : c.tasks)
    for (int run = 0; run < c.runs; ++run) {
      const Task& t = tasks.tasks[task];
      options.seed = run_seed(c.seed, task, run);
      TrajectoryProblem first(world.world, t.start, t.goal, c.problem);
      const Plan previous = plan(first, options);
      if (previous.success) {
        std::mt19937_64 rng(options.seed ^ 0x5DEECE66DULL);
        std::uniform_real_distribution<double> offset(-offset_rad, offset_rad);
        BoundaryState goal = t.goal;
        for (int draw = 0; draw < 20; ++draw) {
          goal = t.goal;
          for (int j = 0; j < world.robot().dof(); ++j)
            goal.q[j] = std::clamp(goal.q[j] + offset(rng), world.robot().bodies[j].limits.lower,
                                   world.robot().bodies[j].limits.upper);
          if (configuration_is_clear(first, goal.q)) break;
        }
        TrajectoryProblem moved(world.world, t.start, goal, c.problem);
        const Plan cold = plan(moved, options);
        const Plan warm = replan(moved, options, previous);  // with sqp: its model and active set too
        rows.push_back({task, run, cold.success, warm.success, cold.stats.compute_s, warm.stats.compute_s,
                        cold.stats.n_eval, warm.stats.n_eval, cold.trajectory.duration,
                        warm.trajectory.duration});
      }
      std::fprintf(stderr, "\r[replan] %d/%d (task %d run %d)   ", ++done, total, task, run);
    }
  std::fprintf(stderr, "\n");
  return rows;
}

std::string replan_csv_text(const std::vector<ReplanRow>& rows) {
  std::ostringstream os;
  os.precision(9);
  os << "task,run,cold_success,warm_success,cold_s,warm_s,cold_n_eval,warm_n_eval,cold_duration_s,"
        "warm_duration_s\n";
  for (const ReplanRow& r : rows)
    os << r.task << ',' << r.run << ',' << r.cold_success << ',' << r.warm_success << ',' << r.cold_s << ','
       << r.warm_s << ',' << r.cold_eval << ',' << r.warm_eval << ',' << r.cold_T << ',' << r.warm_T << '\n';
  return os.str();
}

std::string replan_markdown(const std::vector<ReplanRow>& rows, const BenchConfig& c, double offset_rad) {
  std::vector<double> cold_s, warm_s, cold_T, warm_T, ratio;
  double cold_eval = 0, warm_eval = 0;
  int cold_ok = 0, warm_ok = 0;
  for (const ReplanRow& r : rows) {
    cold_s.push_back(r.cold_s);
    warm_s.push_back(r.warm_s);
    cold_eval += r.cold_eval;
    warm_eval += r.warm_eval;
    cold_ok += r.cold_success;
    warm_ok += r.warm_success;
    if (r.cold_success) cold_T.push_back(r.cold_T);
    if (r.warm_success) warm_T.push_back(r.warm_T);
    if (r.cold_success && r.warm_success) ratio.push_back(r.warm_T / r.cold_T);
  }
  const double n = std::max<std::size_t>(1, rows.size());
  std::ostringstream os;
  os.precision(3);
  os << "## Warm start: re-planning to a goal moved by up to " << offset_rad << " rad per joint\n\n";
  os << "- machine: " << machine_description() << "; one thread; method " << c.methods.front() << "; "
     << rows.size() << " re-plans (" << c.tasks.size() << " tasks x " << c.runs
     << " runs; the first plan must succeed); cold = plan() with the default guess, warm = replan() from "
        "the first solution\n\n";
  os << "| | cold | warm |\n|---|---|---|\n";
  os << "| success | " << 100.0 * cold_ok / n << "% | " << 100.0 * warm_ok / n << "% |\n";
  os << "| compute time median (s) | " << quantile(cold_s, 0.5) << " | " << quantile(warm_s, 0.5) << " |\n";
  os << "| N_eval (mean) | " << cold_eval / n << " | " << warm_eval / n << " |\n";
  os << "| median duration T (s) | " << quantile(cold_T, 0.5) << " | " << quantile(warm_T, 0.5) << " |\n";
  os << "| median T warm / cold (both successful) | | " << quantile(ratio, 0.5) << " |\n";
  return os.str();
}

}  // namespace knotspan::cli
