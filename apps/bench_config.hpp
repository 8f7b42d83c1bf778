#pragma once
// What a benchmark runs: methods x solvers x tasks x runs, with one set of problem and plan options.
#include <cstdint>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace knotspan::cli {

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

// Upper bounds of a benchmark (docs/cli.md, "Bounds"), far above the paper protocol's 64 tasks x 18 runs x 5
// methods x 2 solvers (11,520 plans): every plan is a row kept in memory until the summary (~1 kB), and each
// worker thread plans with its own problem and solver memory.
inline constexpr int kMaxBenchRuns = 1000;       // --runs, per task
inline constexpr int kMaxBenchThreads = 64;      // --threads
inline constexpr long kMaxBenchPlans = 1000000;  // solvers x methods x tasks x runs

// Throws InputError naming the flag: runs and threads within their bounds, and no more plans than
// kMaxBenchPlans.
void check_bench_config(const BenchConfig& c);

// Column label of a row in the summary and the plot: the method, plus the solver when several are compared.
std::string column_label(const BenchConfig& c, const std::string& method, const std::string& solver);
std::vector<std::string> column_labels(const BenchConfig& c);

}  // namespace knotspan::cli
