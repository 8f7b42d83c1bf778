#pragma once
// Warm-start benchmark: for every task, plan to the goal, move the goal a little (a seeded random offset of
// up to `offset_rad` per joint, redrawn until the new goal is clear), then plan to the new goal twice: cold
// (plan(), the default guess) and warm (replan() from the first solution). Same method and options for both.
#include <string>
#include <vector>

#include "bench_config.hpp"

namespace knotspan::cli {

struct ReplanRow {
  int task = 0, run = 0;
  bool cold_success = false, warm_success = false;
  double cold_s = 0, warm_s = 0;
  long cold_eval = 0, warm_eval = 0;
  double cold_T = 0, warm_T = 0;
};

std::vector<ReplanRow> run_replan_benchmark(const LoadedWorld& world, const TaskSet& tasks,
                                            const BenchConfig& config, double offset_rad);
std::string replan_csv_text(const std::vector<ReplanRow>& rows);
std::string replan_markdown(const std::vector<ReplanRow>& rows, const BenchConfig& config, double offset_rad);

}  // namespace knotspan::cli
