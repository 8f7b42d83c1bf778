// `analytic`: spdup3's per-knot-span rows (per_span.hpp) with exact derivatives instead of the hybrid
// rule's finite differences (analytic_sensitivity.hpp).
#include "planner/gradients/analytic_sensitivity.hpp"
#include "planner/gradients/per_span.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

std::unique_ptr<ConstraintFunction> make_analytic(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<PerSpan>(p, l, analytic_sensitivity);
}

}  // namespace knotspan
