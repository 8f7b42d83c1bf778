#pragma once
// The points at which the gradient tests compare the strategies: the paper's random points, near-line points
// and moving boundary states, on several kitchen tasks.
#include <random>
#include <string>
#include <vector>

#include "planner/solve/initial_guess.hpp"
#include "support/kitchen.hpp"

namespace knotspan::test {

// Non-zero boundary velocity and acceleration (alternating signs per joint), so that the boundary control
// points move with T and dC/dT enters every T derivative near the ends.
inline BoundaryState moving(const BoundaryState& s, double v, double a) {
  BoundaryState out = s;
  for (int j = 0; j < s.q.size(); ++j) {
    out.qd[j] = v * (j % 2 ? 1 : -1);
    out.qdd[j] = a * (j % 3 ? 1 : -1);
  }
  return out;
}

// The kitchen's UR5e with the shipped gripper on its flange: TCP, payload and three more clearance rows.
inline const World& kitchen_with_gripper() {
  static const World w(RobotModel::load(RobotFiles{source_path("models/ur5e.urdf"), "", "",
                                                   source_path("models/tools/gripper_2f85.yaml")}),
                       kitchen().scene);
  return w;
}

// The same with the test-data gripper whose palm and one finger pad are boxes (box collision shapes).
inline const World& kitchen_with_box_tool() {
  static const World w(RobotModel::load(RobotFiles{source_path("models/ur5e.urdf"), "", "",
                                                   source_path("tests/data/tools/box_palm_gripper.yaml")}),
                       kitchen().scene);
  return w;
}

// The kitchen's UR5e with jerk limits (tests/data/jerk: 300 rad/s^3, 600 on wrist 3) and torque-rate limits
// (400 N m/s): its jerk and torque-rate rows.
inline const World& kitchen_with_jerk_limits() {
  static const World w(RobotModel::load(RobotFiles{source_path("models/ur5e.urdf"),
                                                   source_path("tests/data/jerk/ur5e.collision.yaml"), "", ""}),
                       kitchen().scene);
  return w;
}

inline TrajectoryProblem gradient_problem(int task, bool moving_boundary, bool tool = false,
                                          bool box_tool = false, bool jerk = false) {
  const Kitchen& k = kitchen();
  BoundaryState start = k.tasks.tasks[task].start, goal = k.tasks.tasks[task].goal;
  if (moving_boundary) {
    start = moving(start, 0.2, 1.0);
    goal = moving(goal, -0.1, 0.5);
  }
  const World& w = jerk       ? kitchen_with_jerk_limits()
                   : box_tool ? kitchen_with_box_tool()
                   : tool     ? kitchen_with_gripper()
                              : k.world;
  return TrajectoryProblem(w.robot(), w.scene(), start, goal, ProblemOptions{});
}

enum class PointKind {
  kPaper,         // paper_guess: control points uniform in [-1, 1] rad, T uniform in [0.1, 2.1] s
  kNearLine,      // the straight line at the estimated duration, control points moved by N(0, 0.05) rad
  kNearLineFast,  // N(0, 0.3) rad and 0.6 x the duration: velocity, acceleration and torque rows matter
};

struct GradientPoint {
  int task = 0;
  bool moving_boundary = false;
  PointKind kind = PointKind::kPaper;
  std::uint64_t seed = 0;
  bool tool = false;  // the gripper on the flange (kitchen_with_gripper)
  bool box_tool = false;  // instead, the box-palm test gripper (kitchen_with_box_tool)
  bool jerk = false;      // instead, the UR5e with jerk limits (kitchen_with_jerk_limits)

  std::vector<double> z(const TrajectoryProblem& p) const {
    if (kind == PointKind::kPaper) return paper_guess(p, seed);
    std::mt19937_64 rng(seed);
    const double sigma = kind == PointKind::kNearLine ? 0.05 : 0.3;
    std::vector<double> z = perturbed_guess(p, straight_line_guess(p, duration_estimate(p)), sigma, rng);
    if (kind == PointKind::kNearLineFast) z[p.t_index()] *= 0.6;
    return z;
  }

  std::string name() const {
    const char* k = kind == PointKind::kPaper      ? "Paper"
                    : kind == PointKind::kNearLine ? "NearLine"
                                                   : "NearLineFast";
    return std::string(k) + "Task" + std::to_string(task) + (moving_boundary ? "Moving" : "Rest") + "Seed" +
           std::to_string(seed) + (tool ? "Gripper" : "") + (box_tool ? "BoxPalm" : "") + (jerk ? "Jerk" : "");
  }
};

inline std::vector<GradientPoint> gradient_points() {
  std::vector<GradientPoint> out;
  // Rest-to-rest tasks and tasks with moving boundary states, each at every kind of point.
  const std::pair<int, bool> tasks[] = {{0, false}, {27, false}, {9, true}, {42, true}};
  std::uint64_t seed = 1000;
  for (const auto& [task, moving] : tasks)
    for (PointKind kind : {PointKind::kPaper, PointKind::kNearLine, PointKind::kNearLineFast})
      out.push_back({task, moving, kind, ++seed, false});
  // More of the paper's random points (several seeds, short and long T).
  for (int task : {5, 60}) out.push_back({task, false, PointKind::kPaper, ++seed, false});
  out.push_back({13, true, PointKind::kPaper, ++seed, false});
  // With the gripper: its TCP-speed, torque and clearance rows near the line and at a moving boundary.
  out.push_back({27, false, PointKind::kNearLineFast, ++seed, true});
  out.push_back({9, true, PointKind::kNearLine, ++seed, true});
  // With box collision shapes on the tool: their clearance rows (box against the kitchen's boxes).
  out.push_back({27, false, PointKind::kNearLineFast, ++seed, false, true});
  out.push_back({0, false, PointKind::kNearLine, ++seed, false, true});
  // With jerk and torque-rate limits: the jerk rows (closed form) and the torque-rate rows at rest and with
  // moving boundaries (dC/dT in their T column), fast enough near the line that some are active.
  out.push_back({27, false, PointKind::kNearLineFast, ++seed, false, false, true});
  out.push_back({9, true, PointKind::kPaper, ++seed, false, false, true});
  return out;
}

}  // namespace knotspan::test
