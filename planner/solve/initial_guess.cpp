#include "planner/solve/initial_guess.hpp"

#include <algorithm>
#include <cmath>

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
  for (int k = 3; k <= basis.num_control() - 4; ++k) {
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
    for (int k = 3; k <= problem.basis().num_control() - 4; ++k) {
      double& c = z[problem.z_index(j, k)];
      c = std::clamp(c + noise(rng), robot.bodies[j].limits.lower, robot.bodies[j].limits.upper);
    }
  return z;
}

}  // namespace knotspan
