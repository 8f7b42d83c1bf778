#pragma once
// The success verdict of a plan, judged against the TRUE limits at the planning samples and at a finer
// re-sampling (so a violation cannot hide between samples). A looser verdict is kept for comparison with
// planners that judge only their samples; the paper itself defines no success criterion.
#include <map>
#include <string>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/util/deadline.hpp"

namespace knotspan {

struct WorstConstraint {
  std::string name;      // e.g. "torque[elbow_joint]" or "collision[wrist_3]"
  std::string obstacle;  // for collision rows: the nearest obstacle (or the self pair)
  double time_s = 0.0;
  double value = 0.0;  // normalised row (<= 0 feasible) or, for clearances, the clearance in metres
  bool is_clearance = false;
};

struct FeasibilityReport {
  bool success = false;  // true limits, planning samples and fine re-sampling
  // Loose: normalised rows <= 0.01 and clearance >= -0.01 m, at the planning samples only (not the paper's).
  bool success_loose = false;
  bool finite = true;          // no NaN/inf anywhere
  // The deadline's grace ended before every sample was judged: no verdict (success and success_loose are
  // false, worst.name says "time limit").
  bool timed_out = false;
  double max_violation = 0.0;  // max normalised kinematic/dynamic row (<= 0 feasible)
  double min_clearance_m = 0.0;
  std::map<std::string, double> family_worst;  // per family: max normalised row, or min clearance (m)
  WorstConstraint worst;                       // the row closest to (or furthest past) its limit
};

// Tolerances of the verdict: rounding only. A plan that touches an obstacle between samples fails (MuJoCo
// would report the contact).
constexpr double kRowTolerance = 1e-9;
constexpr double kClearanceTolerance = 1e-9;

// `deadline`: the check stops when its grace has passed (Deadline::grace_passed), as a report with
// timed_out set; a plan solved until the deadline is still judged within that grace.
FeasibilityReport check_feasibility(const TrajectoryProblem& problem, const SplineTrajectory& traj,
                                    int refine = 10, const Deadline& deadline = {});
inline FeasibilityReport check_feasibility(const TrajectoryProblem& problem, const SplineTrajectory& traj,
                                           const Deadline& deadline) {
  return check_feasibility(problem, traj, 10, deadline);
}

}  // namespace knotspan
