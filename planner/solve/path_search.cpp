#include "planner/solve/path_search.hpp"

#include <algorithm>
#include <cmath>

#include "planner/world/clearance.hpp"
#include "planner/world/coherent_broad_phase.hpp"

namespace knotspan {

bool configuration_is_clear(const TrajectoryProblem& problem, const JointVector& q) {
  const RobotModel& robot = problem.robot();
  const LimitSet& lim = problem.solver_limits();
  return is_clear(robot, problem.scene(), q.data(), lim.self_min_m, lim.external_min_m.data(),
                  problem.options().backend);
}

namespace {

double joint_distance(const JointVector& a, const JointVector& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// Every configuration on the straight segment a-b, at most step apart, is clear (a itself is assumed clear).
bool edge_is_clear(const TrajectoryProblem& p, const JointVector& a, const JointVector& b, double step) {
  const int n = std::max(1, static_cast<int>(std::ceil(joint_distance(a, b) / step)));
  const RobotModel& robot = p.robot();
  const LimitSet& lim = p.solver_limits();
  CoherentBroadPhase broad;  // the points of one edge are a sequence of nearby configurations
  broad.reset(static_cast<int>(robot.external_shapes.size()), static_cast<int>(p.scene().obstacles.size()));
  for (int i = 1; i <= n; ++i) {
    const JointVector q = a + (b - a) * (static_cast<double>(i) / n);
    if (!is_clear(robot, p.scene(), q.data(), lim.self_min_m, lim.external_min_m.data(), p.options().backend,
                  broad))
      return false;
  }
  return true;
}

struct Tree {
  std::vector<JointVector> nodes;
  std::vector<int> parent;
  int nearest(const JointVector& q) const {
    int best = 0;
    double d = 1e300;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double di = (nodes[i] - q).squaredNorm();
      if (di < d) {
        d = di;
        best = static_cast<int>(i);
      }
    }
    return best;
  }
  std::vector<JointVector> path_to_root(int i) const {
    std::vector<JointVector> out;
    for (; i >= 0; i = parent[i]) out.push_back(nodes[i]);
    return out;
  }
};

bool must_end(const PathSearchOptions& o) {
  return (o.cancel && o.cancel->load(std::memory_order_relaxed)) || o.deadline.passed();
}

enum class Extend { kTrapped, kAdvanced, kReached };

Extend extend(const TrajectoryProblem& p, Tree& tree, const JointVector& target, const PathSearchOptions& o) {
  const int near = tree.nearest(target);
  const JointVector& from = tree.nodes[near];
  const double d = joint_distance(from, target);
  const bool reach = d <= o.extend_rad;
  const JointVector to = reach ? target : JointVector(from + (target - from) * (o.extend_rad / d));
  if (!edge_is_clear(p, from, to, o.step_rad)) return Extend::kTrapped;
  tree.nodes.push_back(to);
  tree.parent.push_back(near);
  return reach ? Extend::kReached : Extend::kAdvanced;
}

void shortcut(const TrajectoryProblem& p, std::vector<JointVector>& path, std::mt19937_64& rng,
              const PathSearchOptions& o) {
  for (int k = 0; k < o.shortcut_attempts && path.size() > 2 && !must_end(o); ++k) {
    std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
    std::size_t i = pick(rng), j = pick(rng);
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (edge_is_clear(p, path[i], path[j], o.step_rad)) path.erase(path.begin() + i + 1, path.begin() + j);
  }
}

}  // namespace

std::vector<JointVector> find_path(const TrajectoryProblem& p, std::mt19937_64& rng,
                                   const PathSearchOptions& o) {
  const JointVector& s = p.start().q;
  const JointVector& g = p.goal().q;
  if (edge_is_clear(p, s, g, o.step_rad)) return {s, g};
  const RobotModel& robot = p.robot();
  JointVector lo(s.size()), hi(s.size());
  for (int j = 0; j < robot.dof(); ++j) {
    lo[j] = std::max(robot.bodies[j].limits.lower, std::min(s[j], g[j]) - o.sampling_margin_rad);
    hi[j] = std::min(robot.bodies[j].limits.upper, std::max(s[j], g[j]) + o.sampling_margin_rad);
  }
  Tree a{{s}, {-1}}, b{{g}, {-1}};
  Tree* from = &a;
  Tree* to = &b;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (static_cast<int>(a.nodes.size() + b.nodes.size()) < 2 * o.max_nodes && !must_end(o)) {
    JointVector q(s.size());
    for (int j = 0; j < robot.dof(); ++j) q[j] = lo[j] + unit(rng) * (hi[j] - lo[j]);
    if (extend(p, *from, q, o) != Extend::kTrapped) {
      const JointVector& added = from->nodes.back();
      Extend e;
      do e = extend(p, *to, added, o);
      while (e == Extend::kAdvanced);
      if (e == Extend::kReached) {
        std::vector<JointVector> head = a.path_to_root(static_cast<int>(a.nodes.size()) - 1);
        std::vector<JointVector> tail = b.path_to_root(static_cast<int>(b.nodes.size()) - 1);
        std::reverse(head.begin(), head.end());
        head.insert(head.end(), tail.begin() + 1, tail.end());
        shortcut(p, head, rng, o);
        return head;
      }
    }
    std::swap(from, to);
  }
  return {};
}

std::vector<double> path_guess(const TrajectoryProblem& p, const std::vector<JointVector>& path) {
  // Arc length in joint space (max-norm per segment, which is what the joint limits see).
  std::vector<double> s{0.0};
  for (std::size_t i = 1; i < path.size(); ++i) s.push_back(s.back() + (path[i] - path[i - 1]).norm());
  const double total = std::max(s.back(), 1e-9);
  auto at = [&](double u) {
    const double target = u * total;
    std::size_t i = 1;
    while (i + 1 < path.size() && s[i] < target) ++i;
    const double w = s[i] > s[i - 1] ? std::clamp((target - s[i - 1]) / (s[i] - s[i - 1]), 0.0, 1.0) : 1.0;
    return JointVector(path[i - 1] + (path[i] - path[i - 1]) * w);
  };
  const BSplineBasis& basis = p.basis();
  std::vector<double> z(p.num_z());
  for (int k : p.mutable_controls()) {
    const JointVector q = at(basis.greville(k));
    for (int j = 0; j < p.dof(); ++j) z[p.z_index(j, k)] = q[j];
  }
  double T = 0.2;
  for (int j = 0; j < p.dof(); ++j) {
    double travel = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) travel += std::abs(path[i][j] - path[i - 1][j]);
    const JointLimits& l = p.robot().bodies[j].limits;
    T = std::max({T, 1.875 * travel / l.velocity, std::sqrt(5.77 * travel / l.acceleration)});
  }
  z[p.t_index()] = 1.5 * T;
  return z;
}

}  // namespace knotspan
