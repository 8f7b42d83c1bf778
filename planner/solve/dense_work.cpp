#include "planner/solve/dense_work.hpp"

#include <cstdio>

#include "planner/gradients/constraint_function.hpp"
#include "planner/util/errors.hpp"

namespace knotspan {

namespace {

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

bool slsqp(const SolverOptions& o) {
  return resolved_solver(o.solver, GuessMode::kDefault) == Solver::kSlsqp;
}

bool finite_differences(Method m) {
  return m == Method::kBaseline || m == Method::kSpdup1;
}

// The rows SLSQP is given (SqpCallback): every row of the method's function but the position rows when the
// control points are bounded.
double slsqp_rows(const TrajectoryProblem& problem, const SolverOptions& o) {
  const double rows = num_constraint_rows(o.method, problem);
  const bool skip = o.skip_position_rows && o.bound_control_points && !o.plain;
  return skip ? rows - rows / problem.rows_per_sample() * problem.dof() : rows;
}

struct Excess {
  const char* field = "";
  std::string what;  // empty: within the bounds
};

Excess excess(const TrajectoryProblem& problem, const SolverOptions& o) {
  const double n = problem.num_z();
  if (finite_differences(o.method)) {
    const double rows = static_cast<double>(problem.num_samples()) * problem.rows_per_sample();
    if (rows * n > kMaxDenseJacobianEntries)
      return {"method",
              std::string(method_name(o.method)) + "'s Jacobian here is " + number(rows) + " rows x " +
                  number(n) + " variables = " + number(rows * n) + " entries, above the largest supported " +
                  number(kMaxDenseJacobianEntries) +
                  " (held dense, 128 MB); use spdup2, spdup3 or analytic, or fewer control points or "
                  "samples"};
  }
  if (slsqp(o)) {
    const double work = slsqp_qp_work(problem, o);
    if (work > kMaxSlsqpQpWork)
      return {"solver",
              "slsqp's QP here is (" + number(slsqp_rows(problem, o)) + " rows + 2 x " + number(n) +
                  " variables) x " + number(n) + "^2 = " + number(work) +
                  " operations, above the largest supported " + number(kMaxSlsqpQpWork) +
                  " (NLopt solves it densely, ~0.25 s, and the time limit cannot interrupt it); use "
                  "the sqp, or fewer control points or samples"};
  }
  return {};
}

}  // namespace

double slsqp_qp_work(const TrajectoryProblem& problem, const SolverOptions& o) {
  const double n = problem.num_z();
  return (slsqp_rows(problem, o) + 2.0 * n) * n * n;
}

double dense_jacobian_bytes(const TrajectoryProblem& problem, const SolverOptions& o) {
  const double n = problem.num_z();
  double bytes = 0.0;
  if (finite_differences(o.method))
    bytes += 8.0 * static_cast<double>(problem.num_samples()) * problem.rows_per_sample() * n;
  if (slsqp(o)) bytes += 3.0 * 8.0 * num_constraint_rows(o.method, problem) * n;
  return bytes;
}

std::string dense_work_excess(const TrajectoryProblem& problem, const SolverOptions& o) {
  return excess(problem, o).what;
}

void check_dense_work(const TrajectoryProblem& problem, const SolverOptions& o) {
  const Excess e = excess(problem, o);
  if (!e.what.empty()) throw_input_error("", e.field, e.what);
}

}  // namespace knotspan
