#pragma once
// Each subcommand registers itself on the root app and sets the exit code when it runs.
#include <CLI/CLI.hpp>

namespace knotspan::cli {
void add_info_command(CLI::App& root, int& exit_code);
void add_plan_commands(CLI::App& root, int& exit_code);  // plan, plan-and-verify
void add_sim_commands(CLI::App& root, int& exit_code);   // verify, render
void add_bench_command(CLI::App& root, int& exit_code);
void add_formats_command(CLI::App& root, int& exit_code);
void add_export_command(CLI::App& root, int& exit_code);  // trajectory.json as CSV, ROS 2, URScript
}  // namespace knotspan::cli
