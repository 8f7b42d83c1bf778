// plan(): the initial guess of the request, and for the default mode a multi-start over new guesses (see
// attempt_choice.hpp for which attempt wins).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include "planner/solve/attempt_choice.hpp"
#include "planner/solve/call_end.hpp"
#include "planner/solve/coarse_to_fine.hpp"
#include "planner/solve/dense_work.hpp"
#include "planner/solve/driver_policy.hpp"
#include "planner/solve/elapsed.hpp"
#include "planner/solve/initial_guess.hpp"
#include "planner/solve/path_search.hpp"
#include "planner/solve/plan_stats.hpp"
#include "planner/solve/planner.hpp"
#include "planner/solve/refinement.hpp"
#include "planner/solve/restoration.hpp"
#include "planner/solve/slsqp_rounds.hpp"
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

// plan() with the solver resolved and options.solver.deadline the call's.
Plan plan_with(const TrajectoryProblem& problem, const PlanOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const DriverPolicy& policy = kDriverPolicy;
  // Each attempt ends by its own time limit or the call's deadline, whichever comes first.
  auto budget = [&] { return stage_options(options.solver); };
  if (must_stop(options.solver)) {  // nothing to plan in: the straight line, judged in the grace
    Plan p = stopped_before_solving(problem, options.solver,
                                    straight_line_guess(problem, duration_estimate(problem)),
                                    options.solver.solver);
    set_wall_time(p.stats, seconds_since(t0));
    return p;
  }
  if (options.guess == GuessMode::kPaper) {
    const std::vector<double> guess = paper_guess(problem, options.seed);
    Plan p = solve_refined(problem, budget(), guess);  // one attempt
    const bool restore = options.restoration != Restoration::kNone &&
                         restoration_applies(options.solver.solver, options.guess, options.solver.plain);
    if (restore && needs_restoration(p) && !must_stop(options.solver))
      p = restored_plan(problem, budget(), guess, std::move(p));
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
                             options.solver.max_duration_s, &options.solver.deadline);
  };
  const std::vector<double> line = timed(problem, straight_line_guess(problem, T0));
  // The sqp solves many control points coarse to fine (coarse_to_fine.hpp); SLSQP stays as it was.
  const int coarse = options.solver.solver == Solver::kSqp ? options.coarse_control : 0;
  auto attempt = [&](int a, const std::atomic<bool>* cancel) {
    SolverOptions so = budget();
    if (cancel) {  // the batch's flag (the caller's is passed on to it)
      so.cancel = cancel;
      so.deadline = so.deadline.cancelled_by(cancel);
    }
    std::mt19937_64 rng(attempt_seed(options.seed, a));
    PathSearchOptions search;
    search.deadline = so.deadline;
    search.cancel = so.cancel;
    const std::vector<JointVector> path = find_path(problem, rng, search);
    // The attempt's guess shaped to any level's basis, each from the same random draws.
    const LevelGuess guess = [&, drawn = rng](const TrajectoryProblem& level) {
      std::mt19937_64 r = drawn;
      const bool fine = &level == &problem;
      if (path.size() > 2) return timed(level, path_guess(level, path));
      const std::vector<double> straight = fine ? line : timed(level, straight_line_guess(level, T0));
      if (a == 0) return straight;  // clear (or no path found): the straight line
      return timed(level, perturbed_guess(level, straight, policy.perturbation_step * a, r));  // not it again
    };
    return solve_coarse_to_fine(problem, so, coarse, guess);
  };
  AttemptChoice choice(policy.good_enough_factor * T0);
  const int attempts = 1 + std::max(0, options.restarts);
  const int threads = std::clamp(options.threads, 1, attempts);
  for (int first = 0; first < attempts && !choice.decided(); first += threads) {
    if (first > 0 && must_stop(options.solver)) break;
    const int count = std::min(threads, attempts - first);
    std::vector<Plan> batch(count);
    if (count == 1) {
      batch[0] = attempt(first, nullptr);
    } else {
      // An attempt that is good enough makes every later one of its batch irrelevant (the choice walks in
      // attempt order): those are cancelled, which cannot change the result.
      std::vector<std::atomic<bool>> cancel(count);
      for (auto& c : cancel) c = false;
      std::mutex m;
      std::condition_variable done;
      int running = count;
      std::vector<std::thread> workers;
      for (int i = 0; i < count; ++i)
        workers.emplace_back([&, i] {
          batch[i] = attempt(first + i, &cancel[i]);
          if (choice.good_enough(batch[i]))
            for (int j = i + 1; j < count; ++j) cancel[j] = true;
          const std::lock_guard<std::mutex> lock(m);
          --running;
          done.notify_one();
        });
      // Each worker sees its batch's flag only: the caller's cancellation is passed on to all of them.
      const std::atomic<bool>* caller = options.solver.cancel;
      for (std::unique_lock<std::mutex> lock(m); running > 0;)
        if (!done.wait_for(lock, std::chrono::milliseconds(20), [&] { return running == 0; }) && caller &&
            caller->load())
          for (auto& c : cancel) c = true;
      for (std::thread& w : workers) w.join();
    }
    for (Plan& next : batch) choice.offer(std::move(next));
  }
  return choice.take(seconds_since(t0));
}

// A coarse level below the smallest K of the problem's degree would be no problem at all.
void check_coarse_control(const TrajectoryProblem& problem, const PlanOptions& o) {
  const int smallest = smallest_control_points(problem.basis().degree());
  if (o.coarse_control > 0 && o.coarse_control < smallest)
    throw_input_error("", "coarse control",
                      std::to_string(o.coarse_control) + " is below the smallest K for degree " +
                          std::to_string(problem.basis().degree()) + " (" + std::to_string(smallest) +
                          "; 0: no coarse level)");
}

}  // namespace

Plan plan(const TrajectoryProblem& problem, const PlanOptions& given) {
  const auto t0 = std::chrono::steady_clock::now();
  check_plan_options(given);
  check_coarse_control(problem, given);
  PlanOptions options = given;
  // The call's deadline: every attempt, repair and the SLSQP fallback below end by it.
  options.solver.deadline =
      given.solver.deadline.earlier(Deadline::after(given.time_limit_s)).cancelled_by(given.solver.cancel);
  options.solver.solver = resolved_solver(given.solver.solver, given.guess);
  if (given.restoration == Restoration::kIpopt &&
      !restoration_applies(options.solver.solver, options.guess, options.solver.plain))
    throw_input_error("", "restoration",
                      "ipopt acts only where the sqp solves a single guess (solver sqp with guess paper, not "
                      "plain); here the solver is " + std::string(solver_name(options.solver.solver)) +
                          " with the " + (options.guess == GuessMode::kPaper ? "paper" : "default") + " guess" +
                          (options.solver.plain ? ", plain" : ""));
  check_dense_work(problem, options.solver);  // before any work
  Plan p = plan_with(problem, options);
  // `auto` in the default mode is the sqp, and SLSQP where the sqp's attempts all fail (its restarts and
  // re-timing recover some problems the sqp does not: kitchen task 11 with the gripper, where the sqp's
  // samples straddle a box edge the small finger dips past between them). Said in the notes; an explicit
  // --solver is obeyed as given.
  if (p.success || given.solver.solver != Solver::kAuto || options.solver.solver != Solver::kSqp ||
      must_stop(options.solver)) {
    say_how_the_call_ended(p, options);
    state_the_plan(p, problem, options);
    return p;
  }
  PlanOptions slsqp = options;
  slsqp.solver.solver = Solver::kSlsqp;
  const std::string too_big = dense_work_excess(problem, slsqp.solver);
  if (!too_big.empty()) {
    p.notes.push_back("solver auto: sqp found no plan; slsqp not tried: " + too_big);
    state_the_plan(p, problem, options);
    return p;
  }
  Plan q = plan_with(problem, slsqp);
  add_earlier_work(q.stats, p.stats);
  q.stats.attempts += p.stats.attempts;
  q.stats.sqp_iterations += p.stats.sqp_iterations;
  q.stats.qp_iterations += p.stats.qp_iterations;
  set_wall_time(q.stats, seconds_since(t0));
  q.notes.push_back("solver auto: sqp found no plan (" + p.failure_reason + "); planned with slsqp");
  say_how_the_call_ended(q, options);
  state_the_plan(q, problem, options);
  return q;
}

}  // namespace knotspan
