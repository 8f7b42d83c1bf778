#pragma once
// Exit codes of the knotspan command (documented in README.md).
namespace knotspan::cli {
constexpr int kOk = 0;
constexpr int kInternalError = 1;
constexpr int kBadInput = 2;
constexpr int kNoFeasiblePlan = 3;
constexpr int kFailedVerification = 4;
// An output could not be written (disk full, file size limit, I/O error): the folder keeps what it held
// before the run (planner/io/output_folder.hpp). Worse than 3 and 4: the verdict's files are not there.
constexpr int kOutputFailed = 5;
}  // namespace knotspan::cli
