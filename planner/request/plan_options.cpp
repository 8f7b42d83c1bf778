#include "planner/request/plan_options.hpp"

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

}  // namespace knotspan
