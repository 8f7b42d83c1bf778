#pragma once
// Splitting one benchmark over a job array (`bench --shard I/N`) and merging the shards back
// (`bench --merge DIR...`): a shard runs the (task, run) pairs whose position in the full run is I mod N,
// with the full run's seeds, so the merged rows equal the unsharded run's row for row (wall times aside).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "bench_row.hpp"
#include "cli_common.hpp"

namespace knotspan::cli {

struct Shard {
  int index = 0, count = 1;  // the whole run is shard 0/1
};

// "I/N" with 0 <= I < N; bad input names `flag`.
Shard parse_shard(const std::string& text, const std::string& flag);

// Whether the (task, run) pair at position `pair` of the full run (task position * runs + run) is in `shard`.
inline bool in_shard(const Shard& shard, int pair) {
  return pair % shard.count == shard.index;
}

// Everything that decides a run's rows: models, task file, methods, solvers, tasks, runs, seed and options
// (not the thread count, which does not change them, nor the shard).
nlohmann::json bench_configuration(const BenchConfig& config, const LoadedWorld& world,
                                   const std::string& tasks_file);

// bench_config.json's contents: the configuration plus the shard.
std::string bench_configuration_text(const nlohmann::json& configuration, const Shard& shard);

// The rows of the shard folders `dirs` (each holding runs.csv and bench_config.json, verified.csv with
// --verify) in the unsharded run's order. Bad input, naming the file: a configuration that differs from
// `configuration`, shards of different counts, a shard given twice or missing, rows that are not the shard's.
std::vector<BenchRow> merge_shards(const std::vector<std::string>& dirs, const nlohmann::json& configuration,
                                   const BenchConfig& config);

}  // namespace knotspan::cli
