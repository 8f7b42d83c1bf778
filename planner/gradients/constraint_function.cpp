#include "planner/gradients/constraint_function.hpp"

#include "planner/gradients/strategies.hpp"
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

std::unique_ptr<ConstraintFunction> make_constraint_function(Method m, const TrajectoryProblem& p,
                                                             const LimitSet& l) {
  switch (m) {
    case Method::kBaseline:
      return make_baseline(p, l);
    case Method::kSpdup1:
      return make_spdup1(p, l);
    case Method::kSpdup2:
      return make_spdup2(p, l);
    case Method::kSpdup3:
      return make_spdup3(p, l);
    case Method::kAnalytic:
      return make_analytic(p, l);
  }
  return nullptr;
}

}  // namespace knotspan
