#pragma once
// Wall time since a start point, and the deadline a stage of the solve driver runs by. Internal to
// planner/solve.
#include <chrono>

#include "planner/request/plan_options.hpp"

namespace knotspan {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The options a stage starting now runs with: its deadline is the caller's or time_limit_s from now,
// whichever comes first, and passes at once when `cancel` is set (so the verdict stops too). Every stage
// starts with this and hands the result down unchanged, so the stages nested in it (which start later) all
// keep the one deadline, and a stage called on its own (a test, a direct solve()) still ends time_limit_s
// after it started.
inline SolverOptions stage_options(const SolverOptions& o) {
  SolverOptions s = o;
  s.deadline = o.deadline.earlier(Deadline::after(o.time_limit_s)).cancelled_by(o.cancel);
  return s;
}

// The call is over for this stage: cancelled, or its deadline has passed.
inline bool must_stop(const SolverOptions& o) {
  return (o.cancel && o.cancel->load(std::memory_order_relaxed)) || o.deadline.passed();
}

}  // namespace knotspan
