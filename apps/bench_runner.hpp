#pragma once
// Runs the Table I / Fig. 4 benchmark: tasks x runs x methods, optionally on several threads.
#include <cstdint>
#include <vector>

#include "bench_config.hpp"
#include "bench_row.hpp"
#include "bench_shard.hpp"
#include "cli_common.hpp"

namespace knotspan::cli {

// The seed of one (task, run): shared by every method so that they start from the same guess.
std::uint64_t run_seed(std::uint64_t seed, int task, int run);

// Rows in (solver, method, task, run) order whatever the thread count; with a shard, only its (task, run)
// pairs. Progress on stderr.
std::vector<BenchRow> run_benchmark(const LoadedWorld& world, const TaskSet& tasks, const BenchConfig& config,
                                    const Shard& shard = {});

}  // namespace knotspan::cli
