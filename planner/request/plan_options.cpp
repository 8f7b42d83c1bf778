#include "planner/request/plan_options.hpp"

#include <cmath>
#include <cstdio>

#include "planner/request/problem_options.hpp"
#include "planner/spline/trajectory.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

std::vector<Method> all_methods() {
  return {Method::kBaseline, Method::kSpdup1, Method::kSpdup2, Method::kSpdup3, Method::kAnalytic};
}

const char* method_name(Method m) {
  switch (m) {
    case Method::kBaseline:
      return "baseline";
    case Method::kSpdup1:
      return "spdup1";
    case Method::kSpdup2:
      return "spdup2";
    case Method::kSpdup3:
      return "spdup3";
    case Method::kAnalytic:
      return "analytic";
  }
  return "?";
}

Method parse_method(const std::string& name) {
  for (Method m : all_methods())
    if (name == method_name(m)) return m;
  throw_input_error("", "method",
                    "unknown method '" + name + "' (baseline, spdup1, spdup2, spdup3, analytic)");
}

GuessMode parse_guess(const std::string& name) {
  if (name == "paper") return GuessMode::kPaper;
  if (name == "default") return GuessMode::kDefault;
  throw_input_error("", "guess", "unknown initial-guess mode '" + name + "' (paper or default)");
}

Solver parse_solver(const std::string& name) {
  if (name == "auto") return Solver::kAuto;
  if (name == "slsqp") return Solver::kSlsqp;
  if (name == "sqp") return Solver::kSqp;
  throw_input_error("", "solver", "unknown solver '" + name + "' (auto, slsqp or sqp)");
}

const char* solver_name(Solver s) {
  switch (s) {
    case Solver::kAuto:
      return "auto";
    case Solver::kSlsqp:
      return "slsqp";
    case Solver::kSqp:
      return "sqp";
  }
  return "?";
}

Restoration parse_restoration(const std::string& name) {
  if (name == "auto") return Restoration::kAuto;
  if (name == "ipopt") return Restoration::kIpopt;
  if (name == "none") return Restoration::kNone;
  throw_input_error("", "restoration", "unknown restoration '" + name + "' (auto, ipopt or none)");
}

const char* restoration_name(Restoration r) {
  switch (r) {
    case Restoration::kAuto:
      return "auto";
    case Restoration::kIpopt:
      return "ipopt";
    case Restoration::kNone:
      return "none";
  }
  return "?";
}

bool restoration_applies(Solver resolved, GuessMode guess, bool plain) {
  return resolved == Solver::kSqp && guess == GuessMode::kPaper && !plain;
}

Solver resolved_solver(Solver s, GuessMode guess) {
  if (s != Solver::kAuto) return s;
  return guess == GuessMode::kPaper ? Solver::kSlsqp : Solver::kSqp;
}

namespace {

std::string seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g s", s);
  return b;
}

void int_range(const std::string& field, int value, int lowest, int largest, const char* what) {
  if (value < lowest)
    throw_input_error("", field,
                      std::string(lowest == 0   ? "must not be negative"
                                  : lowest == 1 ? "must be positive"
                                                : "must be at least " + std::to_string(lowest)) +
                          " (got " + std::to_string(value) + ")");
  if (value > largest)
    throw_input_error("", field,
                      std::to_string(value) + " is above the largest supported " + std::to_string(largest) +
                          " (" + what + ")");
}

void tolerance(const std::string& field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) throw_input_error("", field, "must be a finite number >= 0");
}

}  // namespace

void check_plan_options(const PlanOptions& o, const PlanOptionNames& names) {
  int_range(names.restarts, o.restarts, 0, kMaxRestarts, "attempts after the first");
  int_range(names.threads, o.threads, 1, kMaxAttemptThreads, "attempts at a time");
  if (o.coarse_control < 0)
    throw_input_error("", names.coarse_control,
                      "must not be negative (got " + std::to_string(o.coarse_control) + "; 0: none)");
  if (o.coarse_control > 0)
    int_range(names.coarse_control, o.coarse_control, 7, kMaxControlPoints,
              "control points of the coarsest level; 0: none");
  int_range(names.max_evaluations, o.solver.max_evaluations, 1, kMaxEvaluations, "evaluations per solve");
  if (!(o.time_limit_s > 0.0) || std::isnan(o.time_limit_s))
    throw_input_error("", names.time_limit, "must be a positive number of seconds");
  if (o.time_limit_s > kMaxTimeLimit_s)
    throw_input_error(
        "", names.time_limit,
        seconds(o.time_limit_s) + " is above the largest supported " + seconds(kMaxTimeLimit_s));
  if (!(o.solver.time_limit_s > 0.0))
    throw_input_error("", "solver time limit", "must be a positive number of seconds");
  tolerance(names.ftol, o.solver.ftol_rel);
  tolerance(names.xtol, o.solver.xtol_rel);
  tolerance("constraint tolerance", o.solver.constraint_tol);
  if (!(o.solver.min_duration_s > 0.0 && o.solver.min_duration_s < o.solver.max_duration_s))
    throw_input_error("", "min duration", "must be positive and below the max duration");
  if (!(o.solver.max_duration_s <= kMaxTrajectoryDuration_s))
    throw_input_error("", "max duration",
                      seconds(o.solver.max_duration_s) + " is above the largest supported " +
                          seconds(kMaxTrajectoryDuration_s) + " (kMaxTrajectoryDuration_s)");
}

}  // namespace knotspan
