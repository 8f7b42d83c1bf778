#pragma once
// report.html of a benchmark, beside its runs.csv and from the same rows: a static table per method and
// solver (runs, success, compute-time quantiles, median T), then, drawn by the page's script
// (report/src/bench.js), the compute-time distribution per method and solver and T per task.
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "bench_row.hpp"
#include "cli_common.hpp"

namespace knotspan::cli::bench_files {
inline constexpr const char* kReportPage = "report.html";
}  // namespace knotspan::cli::bench_files

namespace knotspan::cli {

// The page embeds one (group, task, run, success, compute_s, duration_s) record per row: ~60 bytes a row,
// ~0.7 MB at the paper protocol's 11,520 plans.
std::string bench_page_text(const std::vector<BenchRow>& rows, const BenchConfig& config,
                            const LoadedWorld& world);

}  // namespace knotspan::cli
