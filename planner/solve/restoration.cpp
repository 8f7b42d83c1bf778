#include "planner/solve/restoration.hpp"

#include <cstdio>
#include <string>

#include "planner/solve/elapsed.hpp"
#include "planner/solve/ipopt_feasibility.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/refinement.hpp"

namespace knotspan {

namespace {

std::string seconds_text(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f s", s);
  return b;
}

}  // namespace

bool needs_restoration(const Plan& failed) {
  return !failed.success && !failed.success_loose && !failed.z.empty();
}

Plan restored_plan(const TrajectoryProblem& problem, const SolverOptions& given,
                   const std::vector<double>& guess, Plan failed) {
  const SolverOptions options = stage_options(given);
  const FeasibilitySearch f = find_feasible_point(problem, options, guess, kRestorationIterations);
  const std::string head = "restoration: the sqp found no plan from its guess (" + failed.stats.solver_status +
                           "); IPOPT from that guess ";
  const std::string work = std::to_string(f.iterations) + " iterations, " + seconds_text(f.seconds);
  failed.stats.n_eval += f.evaluations;
  failed.restoration_used = true;
  if (!f.found || must_stop(options)) {
    failed.notes.push_back(head + (f.found ? "met every row, but no time was left to solve from there ("
                                           : "reached no point that meets every row (" + f.status + ", ") +
                           work + ")");
    return failed;
  }
  Plan p = solve_refined(problem, options, f.z);
  add_earlier_work(p.stats, failed.stats);
  const std::string reached = head + "met every row after " + work + "; the sqp solved from there";
  if (!p.success) {
    failed.stats = p.stats;  // all the work done
    failed.notes.push_back(reached + " and found no plan either (" + p.stats.solver_status + ", worst " +
                           p.check.worst.name + " " + std::to_string(p.check.worst.value) + ")");
    return failed;
  }
  p.notes.push_back(reached);
  p.restoration_used = true;
  return p;
}

}  // namespace knotspan
