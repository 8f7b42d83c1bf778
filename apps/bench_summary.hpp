#pragma once
// What the benchmark reports from its rows: summary.md and the compute-time box plot.
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "bench_row.hpp"
#include "cli_common.hpp"
#include "planner/io/atomic_file.hpp"

namespace knotspan::cli {

std::string summary_markdown(const std::vector<BenchRow>& rows, const BenchConfig& config,
                             const LoadedWorld& world);
// Box plot of compute time per method with success rates (Fig. 4), drawn by gnuplot into the staged file's
// temporary. OutputError naming the file and gnuplot's message when it fails.
void plot_compute_time(StagedFile& png, const std::vector<BenchRow>& rows, const BenchConfig& config);

// The CPU model and logical core count, for the summaries' machine line.
std::string machine_description();

// Linear-interpolated quantile q in [0, 1] of v (0 for an empty v).
double quantile(std::vector<double> v, double q);

}  // namespace knotspan::cli
