#pragma once
// The dense work of a solve: work the time limit cannot interrupt, and memory that grows with rows x
// variables. Two parts of the planner hold such work, and each has a bound (docs/cli.md, "Bounds"), checked
// before a solve begins:
// - SLSQP (NLopt) solves each iteration's QP inside NLopt, densely: a least-squares problem with its rows and
//   both bounds of every variable as rows, ~(rows + 2 variables) x variables^2 operations that neither the
//   time limit nor a cancellation interrupts (both are seen at evaluations). kMaxSlsqpQpWork: ~0.25 s a QP
//   here (measured, kitchen: 2.9e8 in 0.14 s at K = 64 with spdup3, 2.6e9 in 1.1 s at K = 128), 2.5 x the
//   largest the benchmarks give it (baseline at K = 32, 1.9e8). Within it SLSQP's own memory (its Jacobian,
//   NLopt's copy and workspace, ~3 x 8 rows x variables bytes) stays below ~50 MB.
// - baseline and spdup1 differentiate by central differences on z into a dense Jacobian of every sample's
//   rows (8 rows x variables bytes, with either solver): kMaxDenseJacobianEntries is 128 MB, 11 x the
//   largest the benchmarks use (K = 32, 10 samples per span: 1.4e6). Their Jacobians stop part-way at the
//   deadline (ConstraintFunction::stop_by).
// Internal to planner/solve but for the bounds.
#include <string>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/request/plan_options.hpp"

namespace knotspan {

inline constexpr double kMaxSlsqpQpWork = 5e8;
inline constexpr double kMaxDenseJacobianEntries = 16777216.0;  // 2^24

// SLSQP's QP work per iteration for `problem` with these options: (rows + 2 variables) x variables^2.
double slsqp_qp_work(const TrajectoryProblem& problem, const SolverOptions& options);

// The bytes of the dense Jacobians the options' solver and method hold for `problem`: every sample's rows
// x variables for baseline and spdup1, and SLSQP's own (its rows x variables, held by knotspan, NLopt and
// SLSQP's workspace: three times); 0 for the sqp with spdup2, spdup3 or analytic.
double dense_jacobian_bytes(const TrajectoryProblem& problem, const SolverOptions& options);

// Empty when the options' solver (kAuto: the sqp) and method can take `problem` within the bounds, else what
// is over, naming the bound (one line, for an InputError or a plan's note).
std::string dense_work_excess(const TrajectoryProblem& problem, const SolverOptions& options);

// Throws InputError (field "solver" or "method") when dense_work_excess is not empty.
void check_dense_work(const TrajectoryProblem& problem, const SolverOptions& options);

}  // namespace knotspan
