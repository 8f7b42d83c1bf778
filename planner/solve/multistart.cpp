// plan(): the initial guess of the request, and for the default mode a multi-start over new guesses (see
// attempt_choice.hpp for which attempt wins).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <random>
#include <string>
#include <thread>

#include "planner/solve/attempt_choice.hpp"
#include "planner/solve/coarse_to_fine.hpp"
#include "planner/solve/driver_policy.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/path_search.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/refinement.hpp"
#include "planner/solve/restoration.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

// Independent random stream per attempt (splitmix64 of the seed and the attempt index).
std::uint64_t attempt_seed(std::uint64_t seed, int attempt) {
  std::uint64_t x = seed + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(attempt + 1);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// plan() with the solver resolved.
Plan plan_with(const TrajectoryProblem& problem, const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const DriverPolicy& policy = kDriverPolicy;
  // Each attempt may use what is left of the overall budget, so no request outlives its time limit.
  auto budget = [&] {
    SolverOptions s = options.solver;
    s.time_limit_s = std::min(s.time_limit_s, options.time_limit_s - seconds_since(t0));
    return s;
  };
  if (options.guess == GuessMode::kPaper) {
    const std::vector<double> guess = paper_guess(problem, options.seed);
    Plan p = solve_refined(problem, budget(), guess);  // one attempt
    const bool restore = options.restoration != Restoration::kNone &&
                         restoration_applies(options.solver.solver, options.guess, options.solver.plain);
    if (restore && needs_restoration(p) && !(options.solver.cancel && options.solver.cancel->load())) {
      const SolverOptions left = budget();
      if (left.time_limit_s > 0.0) p = restored_plan(problem, left, guess, std::move(p));
    }
    set_wall_time(p.stats, seconds_since(t0));
    return p;
  }

  // Attempts in a fixed order, each from its own random stream: 0 is the straight line when it is
  // collision-free, else an RRT-Connect path; later ones are new RRT-Connect paths (perturbed lines when the
  // line is clear or no path is found). With threads > 1, attempts run in batches of that size; the choice
  // still walks them in attempt order, so the result does not depend on the thread count (only the work done
  // after a winner does).
  const double T0 = duration_estimate(problem);
  // Every default guess starts at the duration its shape needs (with head room), so SQP begins inside the
  // dynamic limits instead of spending its first iterations finding the time scale.
  auto timed = [&](const TrajectoryProblem& level, std::vector<double> z) {
    return time_scaled_guess(level, std::move(z), policy.guess_limit_fraction, options.solver.min_duration_s,
                             options.solver.max_duration_s);
  };
  const std::vector<double> line = timed(problem, straight_line_guess(problem, T0));
  // The sqp solves many control points coarse to fine (coarse_to_fine.hpp); SLSQP stays as it was.
  const int coarse = options.solver.solver == Solver::kSqp ? options.coarse_control : 0;
  auto attempt = [&](int a, const std::atomic<bool>* cancel) {
    std::mt19937_64 rng(attempt_seed(options.seed, a));
    const std::vector<JointVector> path = find_path(problem, rng);
    // The attempt's guess shaped to any level's basis, each from the same random draws.
    const LevelGuess guess = [&, drawn = rng](const TrajectoryProblem& level) {
      std::mt19937_64 r = drawn;
      const bool fine = &level == &problem;
      if (path.size() > 2) return timed(level, path_guess(level, path));
      const std::vector<double> straight = fine ? line : timed(level, straight_line_guess(level, T0));
      if (a == 0) return straight;  // clear (or no path found): the straight line
      return timed(level, perturbed_guess(level, straight, policy.perturbation_step * a, r));  // not it again
    };
    SolverOptions so = budget();
    so.cancel = cancel;
    return solve_coarse_to_fine(problem, so, coarse, guess);
  };
  AttemptChoice choice(policy.good_enough_factor * T0);
  const int attempts = 1 + std::max(0, options.restarts);
  const int threads = std::clamp(options.threads, 1, attempts);
  for (int first = 0; first < attempts && !choice.decided(); first += threads) {
    if (first > 0 && seconds_since(t0) >= options.time_limit_s) break;
    const int count = std::min(threads, attempts - first);
    std::vector<Plan> batch(count);
    if (count == 1) {
      batch[0] = attempt(first, nullptr);
    } else {
      // An attempt that is good enough makes every later one of its batch irrelevant (the choice walks in
      // attempt order): those are cancelled, which cannot change the result.
      std::vector<std::atomic<bool>> cancel(count);
      for (auto& c : cancel) c = false;
      std::vector<std::thread> workers;
      for (int i = 0; i < count; ++i)
        workers.emplace_back([&, i] {
          batch[i] = attempt(first + i, &cancel[i]);
          if (choice.good_enough(batch[i]))
            for (int j = i + 1; j < count; ++j) cancel[j] = true;
        });
      for (std::thread& w : workers) w.join();
    }
    for (Plan& next : batch) choice.offer(std::move(next));
  }
  return choice.take(seconds_since(t0));
}

}  // namespace

Plan plan(const TrajectoryProblem& problem, const PlanOptions& given) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanOptions options = given;
  options.solver.solver = resolved_solver(given.solver.solver, given.guess);
  if (given.restoration == Restoration::kIpopt &&
      !restoration_applies(options.solver.solver, options.guess, options.solver.plain))
    throw_input_error("", "restoration",
                      "ipopt acts only where the sqp solves a single guess (solver sqp with guess paper, not "
                      "plain); here the solver is " + std::string(solver_name(options.solver.solver)) +
                          " with the " + (options.guess == GuessMode::kPaper ? "paper" : "default") + " guess" +
                          (options.solver.plain ? ", plain" : ""));
  Plan p = plan_with(problem, options);
  // `auto` in the default mode is the sqp, and SLSQP where the sqp's attempts all fail (its restarts and
  // re-timing recover some problems the sqp does not: kitchen task 11 with the gripper, where the sqp's
  // samples straddle a box edge the small finger dips past between them). Said in the notes; an explicit
  // --solver is obeyed as given.
  if (p.success || given.solver.solver != Solver::kAuto || options.solver.solver != Solver::kSqp) return p;
  PlanOptions slsqp = options;
  slsqp.solver.solver = Solver::kSlsqp;
  slsqp.time_limit_s = given.time_limit_s - seconds_since(t0);
  if (slsqp.time_limit_s <= 0.0 || (given.solver.cancel && given.solver.cancel->load())) return p;
  Plan q = plan_with(problem, slsqp);
  add_earlier_work(q.stats, p.stats);
  q.stats.attempts += p.stats.attempts;
  q.stats.sqp_iterations += p.stats.sqp_iterations;
  q.stats.qp_iterations += p.stats.qp_iterations;
  set_wall_time(q.stats, seconds_since(t0));
  q.notes.push_back("solver auto: sqp found no plan (" + p.failure_reason + "); planned with slsqp");
  return q;
}

}  // namespace knotspan
