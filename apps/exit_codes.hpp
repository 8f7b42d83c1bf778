#pragma once
// Exit codes of the knotspan command (documented in README.md).
namespace knotspan::cli {
constexpr int kOk = 0;
constexpr int kInternalError = 1;
constexpr int kBadInput = 2;
constexpr int kNoFeasiblePlan = 3;
constexpr int kFailedVerification = 4;
}  // namespace knotspan::cli
