#include "planner/solve/attempt_choice.hpp"

#include "planner/solve/plan_stats.hpp"

namespace knotspan {

void AttemptChoice::offer(Plan next) {
  if (decided()) {
    add_solve(total_, next.stats);  // work done in parallel after the winner
    return;
  }
  const bool better =
      next.success && (!result_.success || next.trajectory.duration < result_.trajectory.duration);
  const bool replace = !have_ || better || (!result_.success && !next.success);
  if (have_) add_solve(total_, replace ? result_.stats : next.stats);  // the stats of the plan let go
  if (replace) result_ = std::move(next);
  have_ = true;
}

Plan AttemptChoice::take(double compute_s) {
  add_solve(total_, result_.stats);
  result_.stats = total_;
  set_wall_time(result_.stats, compute_s);
  return std::move(result_);
}

}  // namespace knotspan
