#pragma once
// The simulator's one error type, and the MuJoCo error/warning handlers that feed it.
//
// MuJoCo's default error handler prints "Press Enter to exit" and blocks on stdin, and its default warning
// handler writes MUJOCO_LOG.TXT into the working directory. Every sim entry point calls
// install_mujoco_handlers() first, so neither can happen: errors become a thrown SimError (MuJoCo is built
// with unwind tables, so the exception crosses its C frames; the mjData involved is discarded), warnings
// are collected and reported with the run.
#include <stdexcept>
#include <string>
#include <vector>

namespace knotspan {

class SimError : public std::runtime_error {
 public:
  explicit SimError(const std::string& message) : std::runtime_error(message) {}
};

/// Idempotent and thread-safe; replaces whatever handlers were installed before.
void install_mujoco_handlers();

/// Warnings MuJoCo reported through mju_warning since the last call, oldest first (this thread only).
std::vector<std::string> take_mujoco_warnings();

}  // namespace knotspan
