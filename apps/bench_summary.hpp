#pragma once
// What the benchmark reports from its rows: summary.md and the compute-time box plot.
#include <string>
#include <vector>

#include "bench_config.hpp"
#include "bench_row.hpp"
#include "cli_common.hpp"

namespace knotspan::cli {

std::string summary_markdown(const std::vector<BenchRow>& rows, const BenchConfig& config,
                             const LoadedWorld& world);
// Box plot of compute time per method with success rates (Fig. 4). Returns "" or the failure reason.
std::string plot_compute_time(const std::string& png, const std::vector<BenchRow>& rows,
                              const BenchConfig& config);

// The CPU model and logical core count, for the summaries' machine line.
std::string machine_description();

// Linear-interpolated quantile q in [0, 1] of v (0 for an empty v).
double quantile(std::vector<double> v, double q);

}  // namespace knotspan::cli
