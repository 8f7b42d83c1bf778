#pragma once
// A collision-free joint-space path for initial guesses when straight lines fail: RRT-Connect (Kuffner and
// LaValle, 2000) with the planner's exact clearance check, then random shortcutting. Beyond the paper: SQP
// then only has to make the path fast and smooth, not find its way out of a dishwasher.
#include <atomic>
#include <random>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/util/deadline.hpp"

namespace knotspan {

struct PathSearchOptions {
  double step_rad = 0.05;   // largest joint move between two clearance checks along an edge
  double extend_rad = 0.6;  // largest joint move of one tree extension
  int max_nodes = 4000;     // per tree
  int shortcut_attempts = 80;
  double sampling_margin_rad = 1.5;  // samples within the start-goal box grown by this (and the joint limits)
  // The search ends (with no path, or its path not shortcut further) at the deadline or when `cancel` is set.
  Deadline deadline;
  const std::atomic<bool>* cancel = nullptr;
};

// Is q clear of the scene and of itself by the solver's clearances?
bool configuration_is_clear(const TrajectoryProblem& problem, const JointVector& q);

// Path start ... goal (at least the two), or empty when none was found within the node budget.
std::vector<JointVector> find_path(const TrajectoryProblem& problem, std::mt19937_64& rng,
                                   const PathSearchOptions& options = {});

// Control points that follow the path (arc-length parametrised, sampled at the Greville abscissae), with a
// duration from the path length and the joint limits.
std::vector<double> path_guess(const TrajectoryProblem& problem, const std::vector<JointVector>& path);

}  // namespace knotspan
