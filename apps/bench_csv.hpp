#pragma once
// The benchmark's per-run tables on disk: runs.csv (written and read back) and verified.csv.
#include <string>
#include <vector>

#include "bench_row.hpp"

namespace knotspan::cli {

// The files' contents, staged by the bench into its folder (planner/io/output_folder.hpp).
std::string runs_csv_text(const std::vector<BenchRow>& rows);
// Reads a runs.csv back (N_con is not stored: rows stay 0 and the summary fills it from the problem).
std::vector<BenchRow> read_runs_csv(const std::string& path);
// method,task,run,verified,first_violation for the runs that were executed in MuJoCo.
std::string verified_csv_text(const std::vector<BenchRow>& rows);

}  // namespace knotspan::cli
