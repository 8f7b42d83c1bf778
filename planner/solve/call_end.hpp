#pragma once
// How plan() and replan() say that their call was cut short: by its deadline (the time limit) or by a
// cancellation. Internal to planner/solve.
#include "planner/solve/plan.hpp"

namespace knotspan {

// When the call's deadline has passed or it was cancelled, a note saying so, and a failure reason that
// begins with it: every stage still at work then was stopped. A plan that passed the verdict is still a plan
// (judged at every sample), but may not be the shortest.
void say_how_the_call_ended(Plan& p, const PlanOptions& o);

}  // namespace knotspan
