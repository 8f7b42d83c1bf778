#include "planner/solve/initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include "planner/robot/collision.hpp"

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
    T = std::max({T, 1.875 * dq / robot.bodies[j].limits.velocity, std::sqrt(5.77 * dq / robot.bodies[j].limits.acceleration)});
  }
  return 1.3 * T;
}

std::vector<double> straight_line_guess(const TrajectoryProblem& problem, double T) {
  const BSplineBasis& basis = problem.basis();
  const int p = basis.degree();
  std::vector<double> z(problem.num_z());
  for (int k = 3; k <= basis.num_control() - 4; ++k) {
    double greville = 0.0;
    for (int i = 1; i <= p; ++i) greville += basis.knots()[k + i];
    greville /= p;
    for (int j = 0; j < problem.dof(); ++j)
      z[problem.z_index(j, k)] = problem.start().q[j] + greville * (problem.goal().q[j] - problem.start().q[j]);
  }
  z[problem.t_index()] = T;
  return z;
}

std::vector<double> perturbed_guess(const TrajectoryProblem& problem, const std::vector<double>& base, double sigma,
                                    std::mt19937_64& rng) {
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

namespace {

double greville(const BSplineBasis& basis, int k) {
  double g = 0.0;
  for (int i = 1; i <= basis.degree(); ++i) g += basis.knots()[k + i];
  return g / basis.degree();
}

double rest_to_rest_time(const RobotModel& robot, int j, double dq) {
  return std::max(1.875 * dq / robot.bodies[j].limits.velocity, std::sqrt(5.77 * dq / robot.bodies[j].limits.acceleration));
}

bool segment_is_clear(const TrajectoryProblem& problem, const JointVector& a, const JointVector& b, int checks) {
  const LimitSet& lim = problem.solver_limits();
  const RobotModel& robot = problem.robot();
  JointVector q(a.size());
  for (int i = 0; i <= checks; ++i) {
    q = a + (b - a) * (static_cast<double>(i) / checks);
    const ClearanceReport r = clearance(robot, problem.scene(), q.data(), problem.options().backend);
    if (!robot.self_pairs.empty() && r.self.distance < lim.self_min_m) return false;
    for (std::size_t e = 0; e < robot.external_shapes.size(); ++e)
      if (r.external[e].obstacle >= 0 && r.external[e].distance < lim.external_min_m[e]) return false;
  }
  return true;
}

}  // namespace

std::vector<double> via_point_guess(const TrajectoryProblem& problem, const JointVector& via, double T) {
  const BSplineBasis& basis = problem.basis();
  std::vector<double> z(problem.num_z());
  for (int k = 3; k <= basis.num_control() - 4; ++k) {
    const double u = greville(basis, k);
    for (int j = 0; j < problem.dof(); ++j) {
      const double a = problem.start().q[j], b = problem.goal().q[j];
      z[problem.z_index(j, k)] = u < 0.5 ? a + 2.0 * u * (via[j] - a) : via[j] + (2.0 * u - 1.0) * (b - via[j]);
    }
  }
  z[problem.t_index()] = T;
  return z;
}

double via_duration_estimate(const TrajectoryProblem& problem, const JointVector& via) {
  double T = 0.2;
  for (int j = 0; j < problem.dof(); ++j) {
    const double dq = std::abs(via[j] - problem.start().q[j]) + std::abs(problem.goal().q[j] - via[j]);
    T = std::max(T, rest_to_rest_time(problem.robot(), j, dq));
  }
  return 1.3 * T;
}

bool find_via_point(const TrajectoryProblem& problem, std::mt19937_64& rng, int attempts, JointVector& via) {
  const RobotModel& robot = problem.robot();
  const JointVector mid = 0.5 * (problem.start().q + problem.goal().q);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int a = 0; a < attempts; ++a) {
    const double spread = 0.3 + 1.2 * a / std::max(1, attempts - 1);  // rad
    via = mid;
    for (int j = 0; j < robot.dof(); ++j)
      via[j] = std::clamp(mid[j] + spread * noise(rng), robot.bodies[j].limits.lower, robot.bodies[j].limits.upper);
    if (segment_is_clear(problem, problem.start().q, via, 24) && segment_is_clear(problem, via, problem.goal().q, 24))
      return true;
  }
  return false;
}

}  // namespace knotspan
