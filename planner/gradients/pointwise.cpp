#include "planner/gradients/pointwise.hpp"

#include <algorithm>

#include "planner/gradients/stopwatch.hpp"

namespace knotspan {

void PointwiseConstraints::evaluate_values_only(const double* z, double* values) {
  ScopedTimer t(timers.constraint_s);
  knotspan::evaluate(problem_, limits_, z, eval_);
  std::copy(eval_.g.data(), eval_.g.data() + eval_.g.size(), values);
}

}  // namespace knotspan
