#include "planner/solve/initial_guess.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/problem/sample_evaluation.hpp"
#include "planner/robot/dynamics.hpp"

namespace knotspan {

std::vector<double> paper_guess(const TrajectoryProblem& problem, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), duration(0.1, 2.1);
  std::vector<double> z(problem.num_z());
  for (int i = 0; i < problem.t_index(); ++i) z[i] = unit(rng);
  z[problem.t_index()] = duration(rng);
  return z;
}

double duration_estimate(const TrajectoryProblem& problem) {
  const RobotModel& robot = problem.robot();
  double T = 0.2;
  for (int j = 0; j < robot.dof(); ++j) {
    const double dq = std::abs(problem.goal().q[j] - problem.start().q[j]);
    T = std::max({T, 1.875 * dq / robot.bodies[j].limits.velocity,
                  std::sqrt(5.77 * dq / robot.bodies[j].limits.acceleration)});
  }
  return 1.3 * T;
}

std::vector<double> straight_line_guess(const TrajectoryProblem& problem, double T) {
  const BSplineBasis& basis = problem.basis();
  std::vector<double> z(problem.num_z());
  for (int k : problem.mutable_controls()) {
    const double greville = basis.greville(k);
    for (int j = 0; j < problem.dof(); ++j)
      z[problem.z_index(j, k)] =
          problem.start().q[j] + greville * (problem.goal().q[j] - problem.start().q[j]);
  }
  z[problem.t_index()] = T;
  return z;
}

std::vector<double> perturbed_guess(const TrajectoryProblem& problem, const std::vector<double>& base,
                                    double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> z = base;
  const RobotModel& robot = problem.robot();
  for (int j = 0; j < problem.dof(); ++j)
    for (int k : problem.mutable_controls()) {
      double& c = z[problem.z_index(j, k)];
      c = std::clamp(c + noise(rng), robot.bodies[j].limits.lower, robot.bodies[j].limits.upper);
    }
  return z;
}

namespace {

// The factor by which the duration of the trajectory of z must grow to meet the scaled limits. Sample by
// sample (the motion values only, as evaluate_motion gives them): a whole Evaluation (~3.5 kB a sample)
// would cost more to allocate than to fill at many samples.
double duration_factor(const TrajectoryProblem& problem, const double* z, double fraction,
                       const Deadline* stop) {
  const LimitSet& lim = problem.solver_limits();
  const SampleContext& ctx = problem.context();
  const int n = problem.dof();
  const double T = z[problem.t_index()];
  Eigen::MatrixXd C;
  problem.control_points(z, C);
  SampleState s;
  SampleValues v;
  std::array<double, kMaxJoints> zero{}, gravity{};
  double f = 0.0;
  for (int i = 0; i < problem.num_samples(); ++i) {
    if (stop && i % 64 == 63 && stop->passed()) return std::numeric_limits<double>::quiet_NaN();
    problem.sample_state(C, T, problem.samples()[i], s);
    evaluate_motion(ctx, s, v);
    sample_torques(ctx, v.fs, zero.data(), zero.data(), gravity.data());  // the worst plant's, with --robust
    for (int j = 0; j < n; ++j) {
      f = std::max({f, std::abs(s.qd[j]) / (fraction * lim.qd_max[j]),
                    std::sqrt(std::abs(s.qdd[j]) / (fraction * lim.qdd_max[j]))});
      // tau(T) = g + r d with r = (T0 / T)^2; the largest r that keeps |tau| within the limit.
      const double L = fraction * lim.tau_max[j], g = gravity[j], d = v.tau[j] - gravity[j];
      if (std::abs(g) >= L || d == 0.0) continue;  // gravity alone decides; timing cannot help
      const double r_max = d > 0.0 ? (L - g) / d : (L + g) / -d;
      f = std::max(f, 1.0 / std::sqrt(r_max));
    }
    f = std::max(f, v.tcp_speed / (fraction * lim.tcp_max));
  }
  return f;
}

}  // namespace

std::vector<double> time_scaled_guess(const TrajectoryProblem& problem, std::vector<double> z,
                                      double fraction, double min_T, double max_T, const Deadline* stop) {
  double& T = z[problem.t_index()];
  if (!(T > 0.0) || !std::isfinite(T)) T = duration_estimate(problem);
  for (int iteration = 0; iteration < 4; ++iteration) {
    const double f = duration_factor(problem, z.data(), fraction, stop);  // reads no distance; NaN: stopped
    if (!(f > 0.0) || !std::isfinite(f)) break;
    const double next = std::clamp(T * f, min_T, max_T);
    const bool settled = std::abs(next - T) <= 1e-3 * T;
    T = next;
    if (settled) break;
  }
  return z;
}

}  // namespace knotspan
