#pragma once
// How to plan: the gradient strategy, the solver, the initial guess and the budgets (plain data, in the spirit
// of Ruckig's input parameters; the algorithms that read them live in gradients/ and solve/).
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "planner/util/deadline.hpp"

namespace knotspan {

/// The gradient strategies of the paper, plus `analytic` (no finite differences).
enum class Method { kBaseline, kSpdup1, kSpdup2, kSpdup3, kAnalytic };

Method parse_method(const std::string& name);  ///< throws InputError naming the value
/// "baseline", "spdup1", "spdup2", "spdup3" or "analytic".
const char* method_name(Method m);
/// Every method, in the paper's order and analytic last.
std::vector<Method> all_methods();

enum class GuessMode { kPaper, kDefault };
/// "paper" or "default"; throws InputError naming the value.
GuessMode parse_guess(const std::string& name);

/// Which SQP solves the NLP: NLopt's SLSQP (with knotspan's restart rounds and candidate choice) or knotspan's
/// own structured SQP (planner/sqp, driven by planner/solve/sqp_driver.cpp). kAuto: sqp in the default mode,
/// SLSQP with the paper's random guesses (the paper's solver for the paper's protocol; the sqp is as good or
/// better on every axis of the default mode's benchmark, docs/bench/sqp, and worse on random guesses).
enum class Solver { kAuto, kSlsqp, kSqp };
Solver parse_solver(const std::string& name);  ///< "auto", "slsqp", "sqp"; throws InputError naming the value
/// "auto", "slsqp" or "sqp".
const char* solver_name(Solver s);
/// The solver kAuto stands for with this guess mode (kSlsqp and kSqp stand for themselves).
Solver resolved_solver(Solver s, GuessMode guess);

/// The sqp's restoration (planner/solve/restoration.hpp) where it solves one guess and ends with a sample
/// that misses a row: kIpopt solves again from a point IPOPT reaches from that guess. kAuto: kIpopt for the
/// sqp with the paper's guess (one guess, no other attempt), none elsewhere; kIpopt is only accepted where
/// kAuto would use it (restoration_applies), so an explicit choice is never silently ignored.
enum class Restoration { kAuto, kIpopt, kNone };
Restoration parse_restoration(const std::string& name);  ///< "auto", "ipopt", "none"; throws InputError
/// "auto", "ipopt" or "none".
const char* restoration_name(Restoration r);
/// Whether the restoration can act for this (resolved) solver, guess mode and SolverOptions::plain.
bool restoration_applies(Solver resolved, GuessMode guess, bool plain);

struct SolverOptions {
  Method method = Method::kSpdup3;
  Solver solver = Solver::kAuto;  ///< plan()/replan() resolve it by the guess mode (resolved_solver)
  int max_evaluations = 400;   ///< NLopt maxeval: SQP iterations including line-search points
  /// Per solve (one attempt with its repairs): it ends by this long after it starts, or by `deadline`.
  double time_limit_s = 20.0;
  double ftol_rel = 1e-6;
  double xtol_rel = 1e-6;
  double constraint_tol = 1e-9;
  double min_duration_s = 0.02;
  double max_duration_s = 120.0;
  /// Bound control points by the joint limits (by the convex-hull property the whole spline then respects
  /// them).
  bool bound_control_points = true;
  /// With bounded control points the position rows can never be violated: SLSQP is not given them (its dense
  /// QP costs grow with every row).
  bool skip_position_rows = true;
  /// Set by another thread when this solve's result is no longer needed: it stops at the next evaluation.
  const std::atomic<bool>* cancel = nullptr;
  /// When the whole call must end: plan() and replan() set it from PlanOptions::time_limit_s (keeping an
  /// earlier one a caller set), and every stage below stops by it as by `cancel`: the path search, each
  /// solve, QP and finite-difference Jacobian, the re-solves and the verdict. None by default.
  Deadline deadline;
  /// The paper's protocol exactly: one SLSQP call with NLopt's own stopping tests, every row (position rows
  /// included), no bounds on the control points, and NLopt's answer judged as it is: no restarts, re-timing,
  /// candidate choice or re-solves (the lower bound on T stays, a negative duration is no trajectory).
  bool plain = false;
};

struct PlanOptions {
  SolverOptions solver;
  GuessMode guess = GuessMode::kDefault;
  std::uint64_t seed = 1;
  int restarts = 8;            ///< default mode: further attempts from new guesses when one fails
  int threads = 1;             ///< default mode: attempts run this many at a time (same result for any count)
  /// The whole plan() or replan() call, set-up, restarts and repairs included (SolverOptions::deadline).
  double time_limit_s = 60.0;
  /// Default mode with the sqp: a problem with at least 1.25 x this many control points is first solved with
  /// K / 2 of them (down to this many, coarse to fine) and the fine solve starts from that plan refitted
  /// (planner/solve/coarse_to_fine.hpp); 0 solves every K directly. SLSQP always solves directly.
  int coarse_control = 16;
  Restoration restoration = Restoration::kAuto;
};

/// Upper bounds on what a request may ask (docs/cli.md, "Bounds"): budgets and counts far above the defaults and
/// what the benchmarks use (8 restarts, 1-8 threads, 400 evaluations, 60 s), beyond which a value is a slip
/// rather than a wish, and checked before any work.
/// - restarts: each is one more attempt (a full solve) kept until the choice; the time limit ends them first.
/// - attempt threads: each holds an attempt's problem and solver memory at once (kPlanMemory x threads).
/// - max evaluations: a cap on each solve's work (the time limit ends it first at any realistic value).
/// - time limit: one day; a longer call is not a planning call.
inline constexpr int kMaxRestarts = 1000;
inline constexpr int kMaxAttemptThreads = 64;
inline constexpr int kMaxEvaluations = 1000000;
inline constexpr double kMaxTimeLimit_s = 86400.0;

/// What a front end calls each checked field in its messages: the C++ field by default, the CLI its flags
/// (--restarts, ...), Python its keywords (restarts, ...).
struct PlanOptionNames {
  std::string restarts = "restarts";
  std::string threads = "threads";
  std::string coarse_control = "coarse control";
  std::string max_evaluations = "max evaluations";
  std::string time_limit = "time limit";
  std::string ftol = "ftol";
  std::string xtol = "xtol";
};

/// Throws InputError naming the field (by `names`) and, for a value beyond them, the bound. plan() and
/// replan() run it; the CLI and the Python module run it on input with their own names.
void check_plan_options(const PlanOptions& options, const PlanOptionNames& names = {});

}  // namespace knotspan
