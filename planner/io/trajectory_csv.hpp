#pragma once
// Reading another planner's trajectory from CSV (knotspan writes trajectory.csv in the same form):
//   t,<joint>_q...,<joint>_qd...,<joint>_qdd...     (qd and qdd columns optional, for all joints or none)
// or bare <joint> columns as positions; verify.csv's former q_<joint>, qd_<joint>, qdd_<joint> still
// read. Columns are matched to the robot's joints by name, in any order;
// times in seconds, strictly increasing, any spacing; lines starting with '#' and blank lines are skipped.
#include <string>
#include <vector>

#include "planner/spline/sampled_trajectory.hpp"

namespace knotspan {

// Throws InputError naming the file, the line and column, and the value.
SampledTrajectory read_trajectory_csv(const std::string& path, const std::vector<std::string>& joints);

}  // namespace knotspan
