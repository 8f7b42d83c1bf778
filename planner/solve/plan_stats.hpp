#pragma once
// How the stats of several solves make up the stats of one plan (PlanStats is in plan.hpp). Every place that
// combines solves goes through these, so what each counts is written down once. Internal to planner/solve.
#include "planner/solve/plan.hpp"

namespace knotspan {

// Another solve of the same call, e.g. an attempt of plan() or a re-solve after a binding re-timing: its
// evaluations, constraint / Jacobian / QP time, SQP and QP iterations and attempts are added; the solver
// status is `other`'s (the later solve), solver_rows the larger. compute_s and solver_s are left alone: the
// caller either measures the call's wall time (set_wall_time) or adds that of sequential solves
// (add_wall_time).
void add_solve(PlanStats& total, const PlanStats& other);

// The wall time of a solve run after (not alongside) the ones in `total`: compute_s and solver_s are added.
void add_wall_time(PlanStats& total, const PlanStats& other);

// A re-solve against tightened limits takes in the work of the solve it continues (`earlier`): evaluations,
// constraint / Jacobian / QP time and wall time. It stays the same attempt, and its iterations, status and
// solver_rows are its own.
void add_earlier_work(PlanStats& later, const PlanStats& earlier);

// A solve of the same attempt at another level of the problem (coarse_to_fine.hpp: the coarse solve before
// the fine one, or both before a direct one): add_earlier_work, and the SQP and QP iterations too, so the plan
// counts every iteration its attempt made. Status, attempts and solver_rows stay the later solve's.
void add_earlier_level(PlanStats& later, const PlanStats& earlier);

// replan()'s fallback to plan() after the warm start failed: the warm start's evaluations and one attempt
// are added, compute_s is the whole replan() call (`compute_s`); the rest stays plan()'s.
void add_failed_warm_start(PlanStats& fallback, const PlanStats& warm, double compute_s);

// The wall-time split of a call measured as `compute_s`: solver_s is what constraints and Jacobians leave
// of it.
void set_wall_time(PlanStats& stats, double compute_s);

}  // namespace knotspan
