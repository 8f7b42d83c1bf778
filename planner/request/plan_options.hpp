#pragma once
// How to plan: the gradient strategy, the solver, the initial guess and the budgets (plain data, in the spirit
// of Ruckig's input parameters; the algorithms that read them live in gradients/ and solve/).
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace knotspan {

// The gradient strategies of the paper, plus `analytic` (no finite differences).
enum class Method { kBaseline, kSpdup1, kSpdup2, kSpdup3, kAnalytic };

Method parse_method(const std::string& name);  // throws InputError naming the value
const char* method_name(Method m);
std::vector<Method> all_methods();

enum class GuessMode { kPaper, kDefault };
GuessMode parse_guess(const std::string& name);

// Which SQP solves the NLP: NLopt's SLSQP (with knotspan's restart rounds and candidate choice) or knotspan's
// own structured SQP (planner/sqp, driven by planner/solve/sqp_driver.cpp). kAuto: sqp in the default mode,
// SLSQP with the paper's random guesses (the paper's solver for the paper's protocol; the sqp is as good or
// better on every axis of the default mode's benchmark, docs/bench/sqp, and worse on random guesses).
enum class Solver { kAuto, kSlsqp, kSqp };
Solver parse_solver(const std::string& name);  // "auto", "slsqp", "sqp"; throws InputError naming the value
const char* solver_name(Solver s);
// The solver kAuto stands for with this guess mode (kSlsqp and kSqp stand for themselves).
Solver resolved_solver(Solver s, GuessMode guess);

// The sqp's restoration (planner/solve/restoration.hpp) where it solves one guess and ends with a sample
// that misses a row: kIpopt solves again from a point IPOPT reaches from that guess. kAuto: kIpopt for the
// sqp with the paper's guess (one guess, no other attempt), none elsewhere; kIpopt is only accepted where
// kAuto would use it (restoration_applies), so an explicit choice is never silently ignored.
enum class Restoration { kAuto, kIpopt, kNone };
Restoration parse_restoration(const std::string& name);  // "auto", "ipopt", "none"; throws InputError
const char* restoration_name(Restoration r);
// Whether the restoration can act for this (resolved) solver, guess mode and SolverOptions::plain.
bool restoration_applies(Solver resolved, GuessMode guess, bool plain);

struct SolverOptions {
  Method method = Method::kSpdup3;
  Solver solver = Solver::kAuto;  // plan()/replan() resolve it by the guess mode (resolved_solver)
  int max_evaluations = 400;   // NLopt maxeval: SQP iterations including line-search points
  double time_limit_s = 20.0;  // per solve
  double ftol_rel = 1e-6;
  double xtol_rel = 1e-6;
  double constraint_tol = 1e-9;
  double min_duration_s = 0.02;
  double max_duration_s = 120.0;
  // Bound control points by the joint limits (by the convex-hull property the whole spline then respects
  // them).
  bool bound_control_points = true;
  // With bounded control points the position rows can never be violated: SLSQP is not given them (its dense
  // QP costs grow with every row).
  bool skip_position_rows = true;
  // Set by another thread when this solve's result is no longer needed: it stops at the next evaluation.
  const std::atomic<bool>* cancel = nullptr;
  // The paper's protocol exactly: one SLSQP call with NLopt's own stopping tests, every row (position rows
  // included), no bounds on the control points, and NLopt's answer judged as it is: no restarts, re-timing,
  // candidate choice or re-solves (the lower bound on T stays, a negative duration is no trajectory).
  bool plain = false;
};

struct PlanOptions {
  SolverOptions solver;
  GuessMode guess = GuessMode::kDefault;
  std::uint64_t seed = 1;
  int restarts = 8;            // default mode: further attempts from new guesses when one fails
  int threads = 1;             // default mode: attempts run this many at a time (same result for any count)
  double time_limit_s = 60.0;  // the whole plan() call, restarts included; each attempt gets what is left
  // Default mode with the sqp: a problem with at least 1.25 x this many control points is first solved with
  // K / 2 of them (down to this many, coarse to fine) and the fine solve starts from that plan refitted
  // (planner/solve/coarse_to_fine.hpp); 0 solves every K directly. SLSQP always solves directly.
  int coarse_control = 16;
  Restoration restoration = Restoration::kAuto;
};

}  // namespace knotspan
