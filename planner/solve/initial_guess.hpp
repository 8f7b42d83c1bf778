#pragma once
// Initial guesses for z.
#include <cstdint>
#include <random>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/util/deadline.hpp"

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

// The shortest duration at which the shape of `z` (its control points) meets `fraction` of the solver's
// velocity, acceleration, torque and TCP-speed limits at every sample: joint speeds scale with 1/T,
// accelerations with 1/T^2 and torques as gravity + (T0/T)^2 (tau(T0) - gravity). Iterated, because boundary
// control points move with T when a boundary state is not at rest. Collision rows do not depend on T and are
// left to the solver. Returns z with that duration (clamped to [min_T, max_T]). `stop`, if given and passed,
// ends the timing part-way (every 64 samples it is asked; 4 passes over 25,100 samples are ~0.2 s): z then
// has the duration reached so far, for a solve that will itself stop at once.
std::vector<double> time_scaled_guess(const TrajectoryProblem& problem, std::vector<double> z,
                                      double fraction, double min_T, double max_T,
                                      const Deadline* stop = nullptr);

}  // namespace knotspan
