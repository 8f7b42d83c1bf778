#include "bench_config.hpp"

#include "planner/util/errors.hpp"

namespace knotspan::cli {

void check_bench_config(const BenchConfig& c) {
  if (c.runs < 1) throw_input_error("", "--runs", "must be positive");
  if (c.runs > kMaxBenchRuns)
    throw_input_error("", "--runs",
                      std::to_string(c.runs) + " is above the largest supported " +
                          std::to_string(kMaxBenchRuns) + " (runs per task)");
  if (c.threads < 1) throw_input_error("", "--threads", "must be positive");
  if (c.threads > kMaxBenchThreads)
    throw_input_error("", "--threads",
                      std::to_string(c.threads) + " is above the largest supported " +
                          std::to_string(kMaxBenchThreads) + " (worker threads)");
  const long plans = static_cast<long>(c.solvers.size()) * static_cast<long>(c.methods.size()) *
                     static_cast<long>(c.tasks.size()) * c.runs;
  if (plans > kMaxBenchPlans)
    throw_input_error("", "--tasks/--runs",
                      std::to_string(c.solvers.size()) + " solvers x " + std::to_string(c.methods.size()) +
                          " methods x " + std::to_string(c.tasks.size()) + " tasks x " +
                          std::to_string(c.runs) + " runs = " + std::to_string(plans) +
                          " plans is above the largest supported " + std::to_string(kMaxBenchPlans));
}

std::string column_label(const BenchConfig& c, const std::string& method, const std::string& solver) {
  return c.solvers.size() > 1 ? method + " (" + solver + ")" : method;
}

std::vector<std::string> column_labels(const BenchConfig& c) {
  std::vector<std::string> out;
  for (const std::string& s : c.solvers)
    for (const std::string& m : c.methods) out.push_back(column_label(c, m, s));
  return out;
}

}  // namespace knotspan::cli
