#pragma once
// How plan() and replan() say that their call was cut short: by its deadline (the time limit) or by a
// cancellation. Internal to planner/solve.
#include "planner/solve/plan.hpp"

namespace knotspan {

// When the call's deadline has passed or it was cancelled, a note saying so, and a failure reason that
// begins with it: every stage still at work then was stopped. A plan that passed the verdict is still a plan
// (judged at every sample), but may not be the shortest.
void say_how_the_call_ended(Plan& p, const PlanOptions& o);

// Why a plan that failed the verdict failed, one cause each, the first that applies: the caller's
// cancellation, the call's deadline (or a verdict cut short by it), a non-finite value, else a violated limit.
PlanStatus failure_status(const Plan& p, const PlanOptions& o);

// The last step of every plan() and replan() call (after say_how_the_call_ended where that applies): the
// plan's status, its KKT certificate (successful plans) and its duration bound. Adds fields only: the plan
// itself is unchanged.
void state_the_plan(Plan& p, const TrajectoryProblem& problem, const PlanOptions& o);

}  // namespace knotspan
