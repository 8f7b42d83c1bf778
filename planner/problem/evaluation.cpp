#include "planner/problem/evaluation.hpp"

namespace knotspan {

void Evaluation::resize(const TrajectoryProblem& problem) {
  const int n = problem.num_samples();
  states.resize(n);
  values.resize(n);
  g.resize(problem.rows_per_sample(), n);
}

namespace {

// T and the control points of z (both evaluations start here).
void set_spline(const TrajectoryProblem& problem, const double* z, Evaluation& out) {
  if (static_cast<int>(out.states.size()) != problem.num_samples()) out.resize(problem);
  out.T = z[problem.t_index()];
  problem.control_points(z, out.C, &out.dC_dT);
}

}  // namespace

bool evaluate(const TrajectoryProblem& problem, const LimitSet& limits, const double* z, Evaluation& out,
              const double* far, const Deadline* stop) {
  // Samples between two looks at the clock: a clock read is ~1 % of the cheapest sample's evaluation.
  constexpr int kSamplesPerClockRead = 8;
  set_spline(problem, z, out);
  const SampleContext& ctx = problem.context();
  out.broad.reset(ctx.layout.n_external, static_cast<int>(ctx.scene->obstacles.size()));
  for (int i = 0; i < problem.num_samples(); ++i) {
    if (stop && i % kSamplesPerClockRead == kSamplesPerClockRead - 1 && stop->passed()) return false;
    problem.sample_state(out.C, out.T, problem.samples()[i], out.states[i]);
    evaluate_values(ctx, out.states[i], out.values[i], &out.broad,
                    far ? far + static_cast<std::ptrdiff_t>(i) * ctx.layout.n_external : nullptr);
    constraint_rows(ctx, limits, out.states[i], out.values[i], out.g.col(i).data());
  }
  return true;
}

void evaluate_motion(const TrajectoryProblem& problem, const double* z, Evaluation& out) {
  set_spline(problem, z, out);
  const SampleContext& ctx = problem.context();
  for (int i = 0; i < problem.num_samples(); ++i) {
    problem.sample_state(out.C, out.T, problem.samples()[i], out.states[i]);
    evaluate_motion(ctx, out.states[i], out.values[i]);
  }
}

}  // namespace knotspan
