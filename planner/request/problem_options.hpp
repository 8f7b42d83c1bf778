#pragma once
// Options that define one trajectory problem (what is optimised and against which limits).
#include <string>

#include "planner/robot/robust_set.hpp"
#include "planner/world/clearance.hpp"

namespace knotspan {

struct ProblemOptions {
  int degree = 5;             ///< p: quintic, so that q, qd, qdd are smooth
  int num_control = 16;       ///< K; K - 6 control points per joint are free
  int samples_per_span = 10;  ///< N_pt = samples_per_span * (K - p)

  /// True requirement: clearance >= safety_margin_m everywhere (paper: 0).
  double safety_margin_m = 0.0;
  /// The solver aims inside the true limits so that the result holds between samples too:
  /// kinematic/dynamic limits scaled by solver_limit_scale, clearances raised by solver_clearance_margin_m.
  double solver_limit_scale = 0.99;
  double solver_clearance_margin_m = 0.0015;

  DistanceBackend backend = DistanceBackend::kFast;

  /// --robust: the torque (and torque-rate) rows hold for every plant of this set (robust_set.hpp); the
  /// default (nothing enabled) plans the nominal plant, bit for bit as without it.
  RobustSpec robust;
};

/// Upper bounds on a problem's size (docs/cli.md, "Bounds"), far above what the shipped tasks, benchmarks and tests
/// use (K <= 32, samples per span <= 40, twice that in a denser re-solve). Why these numbers, with
/// n = (K - 6) dof + 1 variables and N = samples_per_span (K - degree) samples:
/// - K: the sqp's quasi-Newton model and its QP's factors are dense n x n matrices, and the QP's Cholesky
///   factorisation (O(n^3)) is one step the time limit cannot interrupt. At K = 256 and 8 joints n = 2001:
///   32 MB a matrix, ~0.1 s a factorisation (measured here).
/// - samples per span: each sample costs ~14 kB (its rows, Jacobian and tables) and its share of every
///   evaluation; at 100 and K = 256, N = 25100 samples is ~350 MB and ~10 ms an evaluation (kitchen, UR5e).
inline constexpr int kMaxControlPoints = 256;
inline constexpr int kMaxSamplesPerSpan = 100;

/// The memory of one plan() call (one attempt thread) beyond the program and its scene, as measured (kitchen,
/// UR5e, K 16-256, 10-100 samples per span; tests/bad_input/test_memory_bound.cpp holds the CLI to it at the
/// bounds): ~16 kB a sample (evaluation buffers, the verdict's tables, the sqp's rows) and ~64 bytes per
/// variable squared (the sqp's dense quasi-Newton model and its copies, the QP's factors). SLSQP and the
/// finite-difference strategies add their dense Jacobians, bounded in planner/solve/dense_work.hpp
/// (dense_jacobian_bytes); each further attempt thread adds it all again. At the bounds (K = 256, 100
/// samples per span, 8 joints) 16 kB x 25,100 + 64 B x 2001^2 = 0.66 GB; the CLI itself with the kitchen
/// is ~70 MB, and scene_bounds.hpp bounds what a scene adds.
inline constexpr double kPlanBytesPerSample = 16e3;
inline constexpr double kPlanBytesPerVariableSquared = 64.0;
/// The bound above for a problem of `num_samples` samples and `num_variables` variables, in bytes.
inline double plan_memory_bytes(double num_samples, double num_variables) {
  return kPlanBytesPerSample * num_samples + kPlanBytesPerVariableSquared * num_variables * num_variables;
}

/// The fewest control points a problem of this degree takes: degree + 1 for the basis, and 7 so that one is
/// left free between the three at each end that pin the boundary states.
inline int smallest_control_points(int degree) {
  return degree + 1 > 7 ? degree + 1 : 7;
}

/// Throws InputError naming the field (K, degree, samples per span, ...) when the options define no problem
/// or one beyond the bounds above (naming the bound).
/// TrajectoryProblem runs it; callers that take options from users (the Python module) run it on input.
void check_problem_options(const ProblemOptions& options);

/// "fast" or "fcl"; throws InputError naming `field` and the value otherwise.
DistanceBackend parse_distance_backend(const std::string& name, const std::string& field);
/// "fast" or "fcl".
const char* distance_backend_name(DistanceBackend backend);

}  // namespace knotspan
