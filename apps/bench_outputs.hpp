#pragma once
// The files `knotspan bench` writes into its --out folder, named once for the writers and the messages.
namespace knotspan::cli::bench_files {

inline constexpr const char* kRuns = "runs.csv";
inline constexpr const char* kVerified = "verified.csv";
inline constexpr const char* kSummary = "summary.md";
inline constexpr const char* kComputeTimePlot = "compute_time.png";
// The configuration of the run (and its shard), checked by `bench --merge`.
inline constexpr const char* kConfiguration = "bench_config.json";
inline constexpr const char* kReplanRuns = "replan.csv";
inline constexpr const char* kReplanSummary = "replan.md";

}  // namespace knotspan::cli::bench_files
