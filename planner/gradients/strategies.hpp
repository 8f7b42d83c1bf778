#pragma once
// Factories of the individual strategies (internal to planner/gradients).
#include "planner/gradients/constraint_function.hpp"

namespace knotspan {
std::unique_ptr<ConstraintFunction> make_baseline(const TrajectoryProblem& p, const LimitSet& l);
std::unique_ptr<ConstraintFunction> make_spdup1(const TrajectoryProblem& p, const LimitSet& l);
std::unique_ptr<ConstraintFunction> make_spdup2(const TrajectoryProblem& p, const LimitSet& l);
std::unique_ptr<ConstraintFunction> make_spdup3(const TrajectoryProblem& p, const LimitSet& l);
std::unique_ptr<ConstraintFunction> make_analytic(const TrajectoryProblem& p, const LimitSet& l);
}  // namespace knotspan
