#pragma once
// SQP for min cᵀz s.t. g(z) <= 0, bounds: per iteration one QP (qp.hpp) with the damped-BFGS model
// (quasi_newton.hpp), the ℓ1 merit line search (merit.hpp), elastic mode when the linearisation is
// infeasible (elastic.hpp), and the KKT stopping test with the problem's per-row tolerances
// (convergence.hpp).
//
// Why no restarts, re-timing or candidate juggling (as the SLSQP driver needs): the model is reset here when
// a line search fails, the QP's active set is carried from one iteration to the next (and from an earlier
// solve, see SqpWarmStart), the loop stops on the KKT conditions rather than on a step-length test, and the
// point it returns is its own iterate, which is monotone in the merit function.
#include <string>
#include <vector>

#include "planner/sqp/convergence.hpp"
#include "planner/sqp/nlp.hpp"

namespace knotspan::sqp {

enum class SqpStatus {
  kConverged,          // KKT conditions within tolerances
  kStalled,            // feasible, but the objective has not improved by the KKT tolerance (relative) for
                       // SqpOptions::stall_iterations iterations while the KKT test still fails (the
                       // clearance rows are not smooth where the nearest obstacle switches; the point is judged by the caller)
  kInfeasibleQp,       // linearisation infeasible and elastic mode cannot reduce the violation
  kLineSearchFailure,  // no sufficient decrease of the merit even after a model reset
  kIterationLimit,     // iteration or evaluation budget used up
  kStopped,            // Nlp::should_stop() (time limit or cancellation)
  kNonFinite,          // g or J not finite at the starting point
  kQpFailure,          // the QP itself failed (iteration limit or a non-convex model)
};
const char* sqp_status_name(SqpStatus s);

// What replan() hands to the next solve: the model and the last active set.
struct SqpWarmStart {
  Eigen::MatrixXd hessian;  // the assembled model (for inspection and the micro benchmark); empty if stopped
  std::vector<Eigen::MatrixXd> elements;  // the model per element; empty: start from the scaled identity
  std::vector<int> active;  // Nlp numbering: row i, or num_rows + j / num_rows + n + j for z_j's bounds
  double penalty = 0.0;
  double step_bound = 0.0;  // 0: SqpOptions::initial_step_bound
};

struct SqpOptions {
  int max_iterations = 200;
  int max_evaluations = 400;  // calls to Nlp::values (each Jacobian follows one)
  KktTolerances kkt;
  double initial_hessian_scale = 1.0;
  // One damped BFGS model per element when the Nlp declares elements (partitioned_model.hpp), else one
  // dense model. Measured (kitchen, 32 tasks, default guess, loaded): 43 vs 47 evaluations, median 59 vs
  // 68 ms, p95 114 vs 148 ms, median T 2.130 vs 2.134 s.
  bool partitioned_model = true;
  double elastic_penalty = 1e4;  // ρ of elastic mode, times the merit penalty
  // Elastic mode's slacks. An elastic step is solved with one slack for every violated row; where that
  // removes less than 90 % of the violation, it is solved again with a slack of its own for each of the
  // `row_slacks` most violated rows (the rest share one), and so is every further elastic step until a QP
  // is feasible again (0: always one slack). With one slack every violated row must shrink by the same
  // share, so a few rows whose linear models disagree (deep penetrations pushed out through different faces)
  // pin it and the step repairs nothing, not even rows that could be repaired alone; from random guesses that
  // ended solves at INFEASIBLE_QP where the merit could still be lowered. Measured, paper protocol (random
  // guesses), sqp, three seeds x 192 runs: one slack 166 / 158 / 156 successes; this 170 / 167 / 172; own
  // slacks at every elastic step: the same successes at +19 % instructions at K = 32 (this: +1.9 %), 100 own
  // slacks: the same at a third more time (each slack is a QP column).
  int row_slacks = 30;
  double min_step = 1e-6;        // line search fails below this step length
  // Step bound |d_i| <= Δ added to the QP's bounds (Δ adapts: doubled after a full step that reached it,
  // shrunk to the accepted step after a backtrack). Why: until the quasi-Newton model has curvature, the QP
  // of a min-T problem is nearly an LP and proposes steps of radians that the line search must cut back
  // evaluation by evaluation; a remembered step length costs nothing and removes those trials.
  double initial_step_bound = 0.1;
  double max_step_bound = 1.0;
  int stall_iterations = 6;
  // ε-active set: the QP holds the rows with g_i >= −activity · tolerance_i at the iterate (plus those
  // whose multipliers it carries); only those are differentiated. 20 × the acceptance tolerances is 10 % of
  // a limit or 1 cm of clearance: rows farther off cannot bind within one bounded step (if one does, the
  // merit sees it and the next iterate holds it).
  double activity = 20.0;
  // Let the Nlp skip exact values of rows farther inside than the ε-active set that the next linearisation
  // does not carry (Nlp::relax_far_rows): they enter neither the QP nor the merit's violation, so the
  // iterates are the same. Measured (kitchen, default mode): most link-obstacle distances are beyond 1 cm.
  bool relax_far_rows = true;
  // Row violation the QP tolerates (normalised rows): far below the NLP's acceptance tolerances (5e-3, 5e-4
  // m), far above rounding, so near-duplicate rows of adjacent samples are not added one by one.
  double qp_feasibility_tol = 1e-10;
};

struct SqpStats {
  int iterations = 0;
  int evaluations = 0;
  int qp_iterations = 0;
  int elastic_steps = 0;
  int model_resets = 0;
  long qp_rows = 0;  // rows of every QP, summed (mean = qp_rows / iterations)
  double qp_s = 0.0;  // time inside the QP solver
};

struct SqpResult {
  SqpStatus status = SqpStatus::kIterationLimit;
  Eigen::VectorXd z;                           // final iterate
  Eigen::VectorXd g;                           // g(z)
  Eigen::VectorXd lambda, mu_lower, mu_upper;  // multipliers of the last QP (λ: every row, 0 off its rows)
  KktReport kkt;                               // at z with those multipliers
  SqpWarmStart warm;                           // for the next solve
  SqpStats stats;
};

SqpResult solve_sqp(Nlp& nlp, const Eigen::VectorXd& z0, const SqpOptions& options = {},
                    const SqpWarmStart* warm = nullptr);

}  // namespace knotspan::sqp
