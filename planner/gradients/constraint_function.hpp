#pragma once
// The constraint function the solver sees: values g(z) <= 0 and, on request, the Jacobian dg/dz.
// One implementation per gradient strategy of the paper (plus `analytic`), all over the same problem.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "planner/problem/evaluation.hpp"
#include "planner/request/plan_options.hpp"
#include "planner/util/deadline.hpp"

namespace knotspan {

struct ConstraintTimers {
  double constraint_s = 0.0;  // computing values
  double gradient_s = 0.0;    // computing the Jacobian
  long evaluations = 0;       // calls from the solver (N_eval)
};

class ConstraintFunction {
 public:
  virtual ~ConstraintFunction() = default;
  virtual int num_rows() const = 0;
  // values: num_rows(); jacobian: num_rows() x N_z row-major, or null for values only. The same for every
  // strategy: one full evaluation of z (counted, and timed with the values as constraint time), then the
  // strategy's Jacobian (timed as gradient time).
  void evaluate(const double* z, double* values, double* jacobian);
  // The Jacobian at z after evaluate(z, values, nullptr), with no evaluation in between: the second half of
  // evaluate() (timed as gradient time), for a caller that decides from the values whether it needs it.
  void jacobian_after_values(const double* z, double* jacobian);
  // For a row of the solver's vector: which sample and which row within the sample it stands for at the last
  // evaluation (used to report the worst constraint).
  virtual void locate(int row, int& sample, int& row_in_sample) const = 0;
  // An evaluation, and a Jacobian by finite differences on z (baseline, spdup1: 2 N_z full evaluations),
  // stop part-way at this deadline; stopped() then says that the last values or Jacobian are not whole, and
  // the caller must not use them.
  void stop_by(const Deadline& deadline) { deadline_ = deadline; }
  bool stopped() const { return stopped_; }
  ConstraintTimers timers;

 protected:
  // eval_ is sized at the first evaluation (which the deadline may stop part-way).
  ConstraintFunction(const TrajectoryProblem& problem, const LimitSet& limits)
      : problem_(problem), limits_(limits) {}
  // The strategy's num_rows() values from eval_, which holds the evaluation of z.
  virtual void write_values(double* values) = 0;
  // The Jacobian at z (num_rows() x N_z, row-major), with eval_ still holding z's evaluation.
  virtual void write_jacobian(const double* z, double* jacobian) = 0;
  // For write_jacobian's finite differences: true (and stopped()) once the deadline has passed.
  bool stop_now() { return stopped_ = stopped_ || deadline_.passed(); }
  // One full evaluation of z into e for a finite difference; false (and stopped()) when the deadline cut it.
  bool evaluate_into(const double* z, Evaluation& e) {
    if (!knotspan::evaluate(problem_, limits_, z, e, nullptr, &deadline_)) stopped_ = true;
    return !stopped_;
  }
  const TrajectoryProblem& problem_;
  const LimitSet& limits_;
  Evaluation eval_;

 private:
  Deadline deadline_;
  bool stopped_ = false;
};

std::unique_ptr<ConstraintFunction> make_constraint_function(Method m, const TrajectoryProblem& problem,
                                                             const LimitSet& limits);

// N_con of method m's constraint function over `problem` (its num_rows()), without building one.
int num_constraint_rows(Method m, const TrajectoryProblem& problem);

// Forward-difference step of the hybrid rule's differences in q, qd, qdd (spdup2, spdup3; scaled by the size
// of the perturbed value there).
constexpr double kFiniteDifferenceStep = 1e-7;

// Relative step of the central differences on z (baseline, spdup1): h = this * max(1, |z_i|). The cube root
// of the machine epsilon balances the h^2 truncation against the rounding eps/h (both ~4e-11 of g); a forward
// difference's h |g''| / 2 alone is ~4e-5 of the row scale on TCP-speed rows.
constexpr double kCentralDifferenceStep = 6.0554544523933395e-06;  // cbrt(2^-52)

inline double central_step(double z) {
  return kCentralDifferenceStep * std::max(1.0, std::abs(z));
}

}  // namespace knotspan
