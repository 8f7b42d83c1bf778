#include "planner/gradients/constraint_function.hpp"

#include "planner/gradients/strategies.hpp"

namespace knotspan {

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
