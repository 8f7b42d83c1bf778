#pragma once
// Wall time since a start point, for the solve driver's budgets and stats. Internal to planner/solve.
#include <chrono>

namespace knotspan {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace knotspan
