#pragma once
// One run of the benchmark: a (method, solver, task, run) and what the plan reported.
#include <cstdint>
#include <string>

namespace knotspan::cli {

struct BenchRow {
  std::string method;
  int task = 0, run = 0;
  std::uint64_t seed = 0;
  bool success = false, success_loose = false;
  double compute_s = 0, gradient_s = 0, constraint_s = 0, solver_s = 0;
  long n_eval = 0;
  double duration_s = 0, max_violation = 0, min_clearance_m = 0;
  int rows = 0;  // N_con the solver saw
  // With --verify: the successful plan executed in MuJoCo (-1 not run, 0 failed, 1 passed) and its first
  // finding.
  int verified = -1;
  std::string first_violation;
  std::string solver = "slsqp";
  double qp_s = 0;  // of solver_s: inside QP subproblems (sqp only; SLSQP's QP is not timed separately)
  // Largest duration-dependent row against the solver limits (0 binds; a time-optimal plan has one near 0).
  double timing_margin = 0;
  // The plan's status (planner/solve/plan_status.hpp; empty in files without the column), its KKT
  // residuals (NaN: not checked), T_lb and T / T_lb, and whether the IPOPT restoration ran.
  std::string status{};
  double kkt_stationarity = 0, kkt_complementarity = 0, kkt_primal = 0;
  double duration_lb_s = 0, duration_ratio = 0;
  bool restoration_used = false;
};

}  // namespace knotspan::cli
