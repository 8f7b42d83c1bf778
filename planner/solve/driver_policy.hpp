#pragma once
// The fixed choices of knotspan's solve driver (SLSQP rounds, refinement of near misses, binding re-timing
// and the multi-start). A file-level constant rather than a member of SolverOptions / PlanOptions: they are
// how the driver works, not what a request asks for, and the benchmarks' results (docs/bench) are pinned to
// these values. Internal to planner/solve; the acceptance tolerances they refer to are in sqp_callback.hpp.

namespace knotspan {

struct DriverPolicy {
  // --- SLSQP rounds (slsqp_rounds.cpp) ---

  // SLSQP is restarted from where it stopped (a fresh quasi-Newton model) at most this many times per solve;
  // the evaluation and time budgets usually end the run first.
  int max_rounds = 12;
  // Rounds in a row without progress after which the run stops: one when feasible (another round would only
  // polish T), two when infeasible (reaching feasibility is worth one more round than polishing T).
  int feasible_stall_rounds = 1;
  int infeasible_stall_rounds = 2;
  // A round counts as feasible when its worst row is at most this (normalised rows; metres for clearances,
  // against a solver margin of 1.5 mm): SLSQP ends "converged" at ~1e-4 of the tightened solver limits, well
  // inside the true limits, so another round would only burn evaluations.
  double round_feasible_tolerance = 1e-3;
  // A feasible round improves when it shortens T by more than this (relative); an infeasible one when it cuts
  // the worst violation to below this share of the previous round's.
  double round_min_shortening = 1e-4;
  double round_violation_factor = 0.9;
  // A stuck infeasible iterate is re-timed to its dynamic limits; the re-timing counts (and resets the stall
  // count) only when it changes T by more than this share of T, and the run gives up after this many.
  double retime_min_change = 0.01;
  int max_stuck_retimings = 3;
  // Share of the solver's dynamic limits an initial guess or a re-timed iterate is timed to use (3% head room
  // so that SLSQP begins inside the limits).
  double guess_limit_fraction = 0.97;
  // A passing candidate at most this much longer than where SLSQP ended is simply taken; a longer one is kept
  // as the fallback while the end point is repaired (refinement.cpp).
  double fallback_slack = 1.02;

  // --- Refinement of near misses (refinement.cpp) ---

  // Re-solves against tightened limits after a miss between samples (each from where the last ended).
  int refinement_rounds = 2;
  // Only slight misses are repaired: a normalised row over its limit by less than this, or a clearance above
  // minus this (metres); anything worse is not a between-samples miss.
  double refine_max_overshoot = 0.05;
  double refine_max_penetration_m = 0.05;
  // The re-solve aims inside the true limit by this multiple of the miss, plus the acceptance slack (or it
  // lands where it was) and a little more: kAcceptNormalised + refine_scale_extra on the limit scale,
  // kAcceptClearance_m + refine_clearance_extra_m on the clearance margin.
  double refine_miss_factor = 2.0;
  double refine_scale_extra = 0.002;
  double refine_clearance_extra_m = 0.0005;
  // The limit scale is never tightened below this (half the true limits is no longer the same problem).
  double refine_min_limit_scale = 0.5;
  // A plan that is acceptable at its samples (the verdict's loose test) but goes through an obstacle between
  // two of them deeper than refine_max_penetration_m tunnels: its samples are too far apart for the motion
  // (seen on long, slow plans from random guesses: a wrist through a 5 cm board between samples 0.19 s
  // apart). It is solved once more from the same guess with this many times the samples per span (either
  // solver), before the refinement rounds; so is a plan that still misses only between samples after the
  // rounds (sparse samples: at 5 per span a clearance missed by millimetres moves with every re-solve).
  int tunnel_sample_factor = 2;

  // --- Between-sample clearance guard of both solvers (clearance_guard.hpp) ---

  // Either solver converges with many sample rows at the solver margin at once, and a link sweeping past an
  // edge between two of them can then dip to within a tracking error of it (bookshelf, ur10e, sqp: 0.04 mm
  // between samples kept 1.5 mm; kitchen task 2, SLSQP, a paper guess: 0.065 mm; MuJoCo reported both
  // touches). A plan whose clearance anywhere (10x re-sampled) is below this share of the solver clearance
  // margin is re-solved once from where it ended, the margin raised by refine_miss_factor x the shortfall +
  // refine_clearance_extra_m; the re-solve replaces it only if it passes and keeps more clearance.
  double guard_min_clearance_share = 1.0 / 3.0;

  // --- Binding re-timing (refinement.cpp) ---

  // Re-timings of a successful plan whose duration-dependent rows are all slack (each solves on from there).
  int max_slack_retimings = 2;
  // The re-timed plan aims this share of the acceptance tolerance inside the binding limit: just inside, so
  // that it binds and still passes.
  double binding_accept_share = 0.5;
  // A re-timing is worth a solve only when it shortens T by more than this (relative).
  double retime_min_shortening = 1e-4;

  // --- Multi-start (multistart.cpp) ---

  // The first success in attempt order wins unless its duration exceeds this multiple of the limits-based
  // estimate (a poor local optimum that detours): then later attempts run and the shortest success is kept.
  double good_enough_factor = 2.0;
  // Attempt a > 0 on a clear line perturbs it by N(0, perturbation_step * a) radians (further each time).
  double perturbation_step = 0.2;
};

inline constexpr DriverPolicy kDriverPolicy{};

}  // namespace knotspan
