#pragma once
// Initial guesses for z.
#include <cstdint>
#include <random>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"

namespace knotspan {

// The paper's benchmark protocol: every control-point entry uniform in [-1, 1] (absolute radians), T uniform
// in [0.1, 2.1] s, from the given seed.
std::vector<double> paper_guess(const TrajectoryProblem& problem, std::uint64_t seed);

// A duration that the joint velocity and acceleration limits allow for a rest-to-rest move along the straight
// joint-space line (quintic-like profile: peak speed 1.875 dq/T, peak acceleration 5.77 dq/T^2), with head
// room.
double duration_estimate(const TrajectoryProblem& problem);

// Control points on the straight start-goal line in joint space (at the Greville abscissae), duration T.
std::vector<double> straight_line_guess(const TrajectoryProblem& problem, double T);

// `base` with every mutable control point moved by N(0, sigma) radians (clamped to the joint limits).
std::vector<double> perturbed_guess(const TrajectoryProblem& problem, const std::vector<double>& base,
                                    double sigma, std::mt19937_64& rng);

}  // namespace knotspan
