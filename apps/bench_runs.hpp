#pragma once
// The Table I / Fig. 4 benchmark: tasks x runs x methods, optionally on several threads.
#include <cstdint>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace knotspan::cli {

struct BenchRow {
  std::string method;
  int task = 0, run = 0;
  std::uint64_t seed = 0;
  bool success = false, success_loose = false;
  double compute_s = 0, gradient_s = 0, constraint_s = 0, solver_s = 0;
  long n_eval = 0;
  double duration_s = 0, max_violation = 0, min_clearance_m = 0;
  int rows = 0;  // N_con the solver saw
  // With --verify: the successful plan executed in MuJoCo (-1 not run, 0 failed, 1 passed) and its first
  // finding.
  int verified = -1;
  std::string first_violation;
  std::string solver = "slsqp";
  double qp_s = 0;  // of solver_s: inside QP subproblems (sqp only; SLSQP's QP is not timed separately)
  // Largest duration-dependent row against the solver limits (0 binds; a time-optimal plan has one near 0).
  double timing_margin = 0;
};

struct BenchConfig {
  std::vector<std::string> methods;
  std::vector<std::string> solvers{"slsqp"};  // run back to back, same tasks and seeds
  std::vector<int> tasks;
  int runs = 3;
  std::uint64_t seed = 1;
  int threads = 1;
  GuessMode guess = GuessMode::kPaper;
  ProblemOptions problem;
  PlanOptions plan;
  bool verify = false;  // execute every successful plan in MuJoCo
};

// The seed of one (task, run): shared by every method so that they start from the same guess.
std::uint64_t run_seed(std::uint64_t seed, int task, int run);

// Rows in (method, task, run) order whatever the thread count. Progress on stderr.
std::vector<BenchRow> run_benchmark(const LoadedWorld& world, const TaskSet& tasks,
                                    const BenchConfig& config);

void write_runs_csv(const std::string& path, const std::vector<BenchRow>& rows);
// method,task,run,verified,first_violation for the runs that were executed in MuJoCo.
void write_verified_csv(const std::string& path, const std::vector<BenchRow>& rows);
// Reads a runs.csv back (N_con is not stored: rows stay 0 and the summary fills it from the problem).
std::vector<BenchRow> read_runs_csv(const std::string& path);
std::string summary_markdown(const std::vector<BenchRow>& rows, const BenchConfig& config,
                             const LoadedWorld& world);
// Box plot of compute time per method with success rates (Fig. 4). Returns "" or the failure reason.
std::string plot_compute_time(const std::string& png, const std::vector<BenchRow>& rows,
                              const BenchConfig& config);

std::string machine_description();

// Column label of a row in the summary and the plot: the method, plus the solver when several are compared.
std::string column_label(const BenchConfig& c, const std::string& method, const std::string& solver);
std::vector<std::string> column_labels(const BenchConfig& c);

// Linear-interpolated quantile q in [0, 1] of v (0 for an empty v).
double quantile(std::vector<double> v, double q);

}  // namespace knotspan::cli
