#pragma once
// File forms of a VerifyReport: verify.json (summary), verify.csv (per-step series), verify.png (plot).
#include <string>

#include "planner/io/atomic_file.hpp"
#include "sim/verifier.hpp"
#include "sim/verify_report.hpp"

namespace knotspan {

// The file names of a verification in its output folder (written by execute_and_verify and the CLI).
inline constexpr const char* kModelXmlFile = "model.xml";
inline constexpr const char* kVerifyJsonFile = "verify.json";
inline constexpr const char* kVerifyCsvFile = "verify.csv";
inline constexpr const char* kVerifyPlotFile = "verify.png";

// Each file comes as its contents (for a caller that stages it, planner/io/output_folder.hpp) and written
// atomically to a path (planner/io/atomic_file.hpp; OutputError when it cannot be written).

// Summary: pass/fail, violations, per-joint maxima with limits, TCP/contact/tracking maxima, execution info.
// NaN ratios are written as null.
std::string verify_json_text(const VerifyReport& report);
void write_verify_json(const VerifyReport& report, const std::string& path);

// Header row then one row per stored step: t, <j>_q..., <j>_qd..., <j>_qdd..., <j>_q_des..., <j>_tau_cmd...,
// <j>_tau_applied..., <j>_tau_planned... (trajectory.csv's <joint>_<quantity> naming), tcp_speed,
// joint_tracking_error, tcp_tracking_error, min_contact_distance (capped at the contact margin).
std::string verify_csv_text(const VerifyReport& report);
void write_verify_csv(const VerifyReport& report, const std::string& path);

// The static picture of a verification, for terminals and CI logs (report.html is the interactive one): the
// verdict and the first violation as its title, then one panel per constraint family over time against its
// limit (`options` gives the tracking and penetration bounds), each violation's span shaded in its family.
// Runs gnuplot (pngcairo) into the staged file's temporary; throws SimError if gnuplot is missing or cannot
// start, OutputError naming the file and gnuplot's message if it fails.
void write_verify_plot(const VerifyReport& report, const VerifyOptions& options, StagedFile& file);
// The gnuplot script of that picture; `output` is its `set output` line (gnuplot_output()).
std::string verify_plot_script(const VerifyReport& report, const VerifyOptions& options, const std::string& output);
void write_verify_plot(const VerifyReport& report, const VerifyOptions& options, const std::string& path);

}  // namespace knotspan
