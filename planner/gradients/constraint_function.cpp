#include "planner/gradients/constraint_function.hpp"

#include "planner/gradients/per_span.hpp"
#include "planner/gradients/pointwise.hpp"
#include "planner/gradients/stopwatch.hpp"
#include "planner/gradients/strategies.hpp"

namespace knotspan {

void ConstraintFunction::evaluate(const double* z, double* values, double* jacobian) {
  ++timers.evaluations;
  stopped_ = false;
  {
    ScopedTimer t(timers.constraint_s);
    if (!knotspan::evaluate(problem_, limits_, z, eval_, nullptr, &deadline_)) {
      stopped_ = true;  // neither values nor Jacobian are z's
      return;
    }
    write_values(values);
  }
  if (jacobian) jacobian_after_values(z, jacobian);
}

void ConstraintFunction::jacobian_after_values(const double* z, double* jacobian) {
  ScopedTimer t(timers.gradient_s);
  stopped_ = false;
  write_jacobian(z, jacobian);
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

int num_constraint_rows(Method m, const TrajectoryProblem& p) {
  switch (m) {
    case Method::kBaseline:
    case Method::kSpdup1:
    case Method::kSpdup2:
      return PointwiseConstraints::rows_for(p);
    case Method::kSpdup3:
    case Method::kAnalytic:
      return PerSpan::rows_for(p);
  }
  return 0;
}

}  // namespace knotspan
