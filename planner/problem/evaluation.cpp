#include "planner/problem/evaluation.hpp"

#include <algorithm>

namespace knotspan {

bool Evaluation::resize(const TrajectoryProblem& problem, const Deadline* stop) {
  // Samples a step: ~3.6 MB, a few ms of page faults.
  constexpr std::size_t kStep = 1024;
  const auto n = static_cast<std::size_t>(problem.num_samples());
  if (static_cast<std::size_t>(g.cols()) != n || g.rows() != problem.rows_per_sample())
    g.resize(problem.rows_per_sample(), static_cast<Eigen::Index>(n));
  states.resize(n);
  if (values.size() > n) values.resize(n);
  values.reserve(n);
  while (values.size() < n) {
    if (stop && stop->passed()) return false;
    values.resize(std::min(n, values.size() + kStep));
  }
  return true;
}

namespace {

// T and the control points of z (both evaluations start here); false when `stop` cut the buffers' sizing.
bool set_spline(const TrajectoryProblem& problem, const double* z, Evaluation& out, const Deadline* stop) {
  const auto n = static_cast<std::size_t>(problem.num_samples());
  if ((out.states.size() != n || out.values.size() != n) && !out.resize(problem, stop)) return false;
  out.T = z[problem.t_index()];
  problem.control_points(z, out.C, &out.dC_dT);
  return true;
}

}  // namespace

bool evaluate(const TrajectoryProblem& problem, const LimitSet& limits, const double* z, Evaluation& out,
              const double* far, const Deadline* stop) {
  // Samples between two looks at the clock: a clock read is ~1 % of the cheapest sample's evaluation.
  constexpr int kSamplesPerClockRead = 8;
  if (!set_spline(problem, z, out, stop)) return false;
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
  set_spline(problem, z, out, nullptr);
  const SampleContext& ctx = problem.context();
  for (int i = 0; i < problem.num_samples(); ++i) {
    problem.sample_state(out.C, out.T, problem.samples()[i], out.states[i]);
    evaluate_motion(ctx, out.states[i], out.values[i]);
  }
}

}  // namespace knotspan
