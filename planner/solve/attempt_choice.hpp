#pragma once
// plan()'s choice among its attempts, walked in attempt order (whatever order they finished in): the first
// success wins unless its duration is far above the limits-based estimate (a poor local optimum that
// detours); then later attempts are offered too and the shortest success is kept. While nothing succeeds,
// the latest failure is the one reported. The work of every attempt offered, chosen or not, is counted in
// the result's stats. Internal to planner/solve.
#include "planner/solve/plan.hpp"

namespace knotspan {

class AttemptChoice {
 public:
  // good_duration_s: the longest duration a success may have to end the search (a multiple of the estimate).
  explicit AttemptChoice(double good_duration_s) : good_duration_s_(good_duration_s) {}

  // A success short enough to end the search. (Read-only: safe from the attempts' threads.)
  bool good_enough(const Plan& p) const { return p.success && p.trajectory.duration <= good_duration_s_; }
  // The choice is made: no later attempt can change it.
  bool decided() const { return have_ && good_enough(result_); }
  // The next attempt, in attempt order.
  void offer(Plan next);
  // The chosen plan with the stats of all the work offered and the call's wall time `compute_s`.
  Plan take(double compute_s);

 private:
  double good_duration_s_;
  bool have_ = false;
  Plan result_;
  PlanStats total_;  // of the attempts offered and let go
};

}  // namespace knotspan
