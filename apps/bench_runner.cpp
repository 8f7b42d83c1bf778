#include "bench_runner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include "planner/solve/planner.hpp"
#include "sim/verifier.hpp"

namespace knotspan::cli {

std::uint64_t run_seed(std::uint64_t seed, int task, int run) {
  // splitmix64 of a packed key: independent streams per (task, run), reproducible from the one seed.
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(task) * 1000003ULL +
                    static_cast<std::uint64_t>(run);
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::vector<BenchRow> run_benchmark(const LoadedWorld& world, const TaskSet& tasks, const BenchConfig& c,
                                    const Shard& shard) {
  struct Job {
    std::string method;
    int task, run;
    std::string solver;
  };
  // Rows in runs.csv's order (solver, method, task, run); run in the order (task, run, method, solver), so
  // that the solvers and methods compared take turns on the same core minute by minute: a core that changes
  // speed (this machine's do, by ~40 %) then slows them alike instead of one of them.
  std::vector<Job> jobs;
  std::vector<std::array<int, 4>> turn;  // (task position, run, method, solver) of each job
  for (std::size_t s = 0; s < c.solvers.size(); ++s)
    for (std::size_t m = 0; m < c.methods.size(); ++m)
      for (std::size_t t = 0; t < c.tasks.size(); ++t)
        for (int r = 0; r < c.runs; ++r)
          if (in_shard(shard, static_cast<int>(t) * c.runs + r)) {
            jobs.push_back({c.methods[m], c.tasks[t], r, c.solvers[s]});
            turn.push_back({static_cast<int>(t), r, static_cast<int>(m), static_cast<int>(s)});
          }
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return turn[a] < turn[b]; });
  std::vector<BenchRow> rows(jobs.size());
  std::unique_ptr<SimModel> sim;
  if (c.verify) sim = std::make_unique<SimModel>(SimModel::build(world.world));
  std::atomic<std::size_t> next{0};
  std::mutex progress;
  std::size_t done = 0;
  auto worker = [&] {
    for (std::size_t k = next++; k < jobs.size(); k = next++) {
      const std::size_t i = order[k];
      const Job& j = jobs[i];
      const Task& task = tasks.tasks[j.task];
      PlanRequest request(world.world, task.start, task.goal, c.problem, c.plan);
      PlanOptions& o = request.plan;
      o.solver.method = parse_method(j.method);
      o.solver.solver = parse_solver(j.solver);
      o.guess = c.guess;
      o.seed = run_seed(c.seed, j.task, j.run);
      const TrajectoryProblem problem(request);
      Plan p = plan(problem, o);
      BenchRow& row = rows[i];
      row = {j.method,
             j.task,
             j.run,
             o.seed,
             p.success,
             p.success_loose,
             p.stats.compute_s,
             p.stats.gradient_s,
             p.stats.constraint_s,
             p.stats.solver_s,
             p.stats.n_eval,
             p.trajectory.duration,
             p.check.max_violation,
             p.check.min_clearance_m,
             p.stats.solver_rows > 0 ? p.stats.solver_rows : num_constraint_rows(o.solver.method, problem),
             -1,
             {},
             j.solver,
             p.stats.qp_s};
      row.timing_margin = p.timing.value;
      row.status = to_string(p.status);
      row.kkt_stationarity = p.kkt.stationarity;
      row.kkt_complementarity = p.kkt.complementarity;
      row.kkt_primal = p.kkt.primal;
      row.duration_lb_s = p.duration_bound.lower_s;
      row.duration_ratio = p.duration_ratio;
      row.restoration_used = p.restoration_used;
      if (sim && p.success) {
        VerifyOptions vo;
        vo.keep_series = false;  // no verify.csv here
        const VerifyReport report =
            verify(*sim, p.trajectory, ExecutionOptions{}, vo);  // one mjData per call: thread-safe
        row.verified = report.passed ? 1 : 0;
        if (!report.violations.empty())
          row.first_violation = report.violations.front().check + " " + report.violations.front().subject;
      }
      std::lock_guard<std::mutex> lock(progress);
      ++done;
      const int width = 40, filled = static_cast<int>(width * done / jobs.size());
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs (%s %s task %d run %d: %s %.3f s)   ",
                   std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(), done,
                   jobs.size(), j.method.c_str(), j.solver.c_str(), j.task, j.run, p.success ? "ok" : "fail",
                   p.stats.compute_s);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, c.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::fprintf(stderr, "\n");
  return rows;
}

}  // namespace knotspan::cli
