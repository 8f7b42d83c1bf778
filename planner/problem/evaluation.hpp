#pragma once
// One full constraint evaluation of z: control points, the state at every sample, the physical values and the
// normalised rows. Buffers are sized once per problem, at the first evaluation, and reused (no allocation
// per evaluation).
#include <Eigen/Core>
#include <vector>

#include "planner/problem/trajectory_problem.hpp"
#include "planner/util/deadline.hpp"

namespace knotspan {

struct Evaluation {
  double T = 0.0;
  Eigen::MatrixXd C, dC_dT;
  std::vector<SampleState> states;
  std::vector<SampleValues> values;
  Eigen::MatrixXd g;  // rows_per_sample x num_samples: column i holds sample i's rows
  CoherentBroadPhase broad;

  // Sizes the buffers for `problem`. The values are ~3.5 kB a sample (88 MB at the size bounds), and
  // touching fresh memory costs ~10 us a page here (~0.2 s at the bounds): they grow in steps, and with
  // `stop` passed the sizing ends part-way (false); the next call goes on from there.
  bool resize(const TrajectoryProblem& problem, const Deadline* stop = nullptr);
  const double* rows(int sample) const { return g.data() + static_cast<std::ptrdiff_t>(sample) * g.rows(); }
};

// `far`, if given: num_samples x n_external distances, sample-major, passed on to evaluate_values (a shape
// certainly farther than its far from every obstacle reads "none within far"); null: every distance exact.
// `stop`, if given: the evaluation ends part-way once that deadline has passed (seen every few samples: one
// sample near a large mesh scans all its triangles) and returns false; `out` then holds only part of z's rows
// and must not be used. True: every sample evaluated.
bool evaluate(const TrajectoryProblem& problem, const LimitSet& limits, const double* z, Evaluation& out,
              const double* far = nullptr, const Deadline* stop = nullptr);
// States and motion values only (evaluate_motion: frames, torques, TCP speed; no distances, no rows).
void evaluate_motion(const TrajectoryProblem& problem, const double* z, Evaluation& out);

}  // namespace knotspan
