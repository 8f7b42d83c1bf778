#pragma once
// A time-optimal plan has a binding row. Played back faster, the same path keeps its position and clearance
// rows; only the rows that depend on the duration (joint velocity, acceleration, torque, TCP speed) grow. So
// when all of those are slack, the plan is not time-optimal, whatever the solver reported.
#include <string>

#include "planner/problem/trajectory_problem.hpp"

namespace knotspan {

struct TimingMargin {
  double value =
      -1.0;         // max over the planning samples of the duration-dependent rows (solver limits; 0 binds)
  std::string row;  // e.g. "torque[elbow_joint]"
  double time_s = 0.0;
};

TimingMargin timing_margin(const TrajectoryProblem& problem, const double* z);

// A binding row is one within this of its solver limit (the solver's acceptance tolerance on normalised
// rows).
bool is_binding(const TimingMargin& m, double tolerance);

}  // namespace knotspan
