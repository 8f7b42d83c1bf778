// `spdup3`: spdup2's hybrid chain rule, aggregated per knot span (per_span.hpp).
#include "planner/gradients/hybrid_sensitivity.hpp"
#include "planner/gradients/per_span.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

std::unique_ptr<ConstraintFunction> make_spdup3(const TrajectoryProblem& p, const LimitSet& l) {
  return std::make_unique<PerSpan>(p, l, hybrid_sensitivity);
}

}  // namespace knotspan
